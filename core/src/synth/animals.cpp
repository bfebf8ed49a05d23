#include "retarget2d/synth/animals.h"

#include "retarget2d/error.h"
#include "retarget2d/synth/gait.h"

#include <array>
#include <cmath>
#include <random>

namespace retarget2d {
namespace {

using Layer = Anatomy::Layer;
using Tone = Anatomy::Tone;
using Segment = Anatomy::Segment;

// Uniform in [lo, hi) from mt19937 bits alone, so the same seed draws the same character with any
// standard library (std::uniform_real_distribution is implementation-defined).
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (rng() >> 8) * (1.0 / (1 << 24));
}

// What tells one animal from another, before features: body lengths and degrees as in Anatomy.
struct Build {
  double body_r = 0.25;
  double leg = 1, leg_r = 1; // leg length and thickness, relative to the horse's
  double neck = 0.62, neck_angle = -58, neck_r = 0.11;
  bool neck_dip = false; // the neck runs forward and down before it rises (camels)
  double head = 0.5, head_angle = 48, head_r0 = 0.12, head_r1 = 0.085;
  double ear = 0.08, ear_angle = -105, ear_r0 = 0.045, ear_r1 = 0.012;
  bool two_ears = false; // the far ear shows behind the near one
  double tail = 0.6, tail_r0 = 0.06, tail_r1 = 0.035, tail_angle0 = 115, tail_angle1 = 100;
  Tone tail_tone = Tone::Mane;
  bool paws = false, paces = false;
  std::array<cv::Scalar, 5> colours;            // coat, shade, dark (outline, hooves), mane, light
  std::vector<Segment> before_head, after_head; // features, drawn behind or over the head
};

// Proportions a seed varies, as factors of the canonical animal's.
struct Variation {
  double leg = 1, thick = 1, neck = 1, head = 1, tail = 1;
};

// One leg, upper to lower: three segments and the foot, hanging from `root`.
void add_leg(Anatomy& a, const std::string& root, const std::string& id, const std::array<std::string, 3>& joints,
             const std::array<double, 4>& lengths, const std::array<double, 4>& angles,
             const std::array<double, 5>& radii, Layer layer) {
  const Tone tone = layer == Layer::Far ? Tone::Shade : Tone::Coat;
  std::string parent = root;
  for (int i = 0; i < 4; ++i) {
    const std::string name = (i < 3 ? joints[i] : std::string("foot")) + "_" + id;
    a.segments.push_back({name, parent, lengths[i], angles[i], radii[i], radii[i + 1], layer, tone});
    parent = name;
  }
}

Anatomy build(const std::string& animal, const Build& b, const Variation& v) {
  Anatomy a;
  a.animal = animal;
  a.paws = b.paws, a.paces = b.paces;
  a.coat = b.colours[0], a.shade = b.colours[1], a.dark = b.colours[2], a.mane = b.colours[3];
  a.light = b.colours[4];
  const double r = b.body_r * v.thick, head = b.head * v.head, neck = b.neck * v.neck, tail = b.tail * v.tail;
  auto add = [&](Segment s) { a.segments.push_back(std::move(s)); };
  const double tail_mid_r = 0.5 * (b.tail_r0 + b.tail_r1);
  add({"tail_root", "hip", 0.16, 200, r * 0.85, b.tail_r0, Layer::Body, Tone::Coat});
  add({"tail_mid", "tail_root", 0.5 * tail, b.tail_angle0, b.tail_r0, tail_mid_r, Layer::Body, b.tail_tone});
  add({"tail_tip", "tail_mid", 0.5 * tail, b.tail_angle1, tail_mid_r, b.tail_r1, Layer::Body, b.tail_tone});
  add({"withers", "hip", 1.0, -3, r, r * 1.05, Layer::Body, Tone::Coat});
  const double neck_r = b.neck_r * std::sqrt(v.thick);
  if (b.neck_dip) {
    add({"neck_mid", "withers", 0.55 * neck, 15, r * 0.7, neck_r * 1.15, Layer::Body, Tone::Coat});
    add({"poll", "neck_mid", 0.55 * neck, -80, neck_r * 1.15, neck_r, Layer::Body, Tone::Coat});
  } else {
    add({"poll", "withers", neck, b.neck_angle, r * 0.8, neck_r, Layer::Body, Tone::Coat});
  }
  for (const Segment& s : b.before_head) add(s);
  const double ear = (b.ear + 0.8 * b.head_r0) * v.head; // from the back of the skull, out of it by b.ear
  if (b.two_ears)
    add({"ear_tip_far", "poll", ear * 0.95, b.ear_angle - 28, b.ear_r0 * v.head, b.ear_r1, Layer::Body, Tone::Shade});
  add({"nose", "poll", head, b.head_angle, b.head_r0 * v.head, b.head_r1 * v.head, Layer::Body, Tone::Coat});
  add({"ear_tip", "poll", ear, b.ear_angle, b.ear_r0 * v.head, b.ear_r1, Layer::Body, Tone::Shade});
  for (const Segment& s : b.after_head) add(s);

  const double L = b.leg * v.leg, lr = b.leg_r * std::sqrt(v.thick);
  for (const Layer layer : {Layer::Far, Layer::Near}) {
    // Far legs stand a step apart from the near ones, so all four show in side view.
    // Paws point forward: their legs stand further apart, so no paw hides another.
    const double spread = (layer == Layer::Far ? -1 : 1) * (b.paws ? 12 : 7);
    const std::string side = layer == Layer::Far ? "far" : "near";
    if (b.paws) {
      add_leg(a, "withers", "front_" + side, {"shoulder", "elbow", "knee"}, {0.24, 0.3 * L, 0.3 * L, 0.11},
              {100 + spread, 92 + spread, 88 + spread, 10}, {0.15 * lr, 0.1 * lr, 0.07 * lr, 0.06 * lr, 0.05 * lr},
              layer);
      add_leg(a, "hip", "hind_" + side, {"stifle", "hock", "fetlock"}, {0.36 * L, 0.34 * L, 0.3 * L, 0.12},
              {65 - spread, 122 - spread, 95 - spread, 10}, {0.17 * lr, 0.1 * lr, 0.07 * lr, 0.06 * lr, 0.05 * lr},
              layer);
    } else {
      add_leg(a, "withers", "front_" + side, {"shoulder", "elbow", "knee"}, {0.24, 0.28 * L, 0.3 * L, 0.36 * L},
              {100 + spread, 95 + spread, 90 + spread, 90 + 0.5 * spread},
              {0.15 * lr, 0.11 * lr, 0.065 * lr, 0.055 * lr, 0.06 * lr}, layer);
      add_leg(a, "hip", "hind_" + side, {"stifle", "hock", "fetlock"}, {0.38 * L, 0.36 * L, 0.34 * L, 0.08},
              {72 - spread, 118 - spread, 88 - spread, 80 - spread},
              {0.17 * lr, 0.1 * lr, 0.065 * lr, 0.055 * lr, 0.06 * lr}, layer);
    }
  }
  return a;
}

// A shape carried by its parent: not a bone.
Segment feature(const std::string& name, const std::string& parent, double along, double offset, double length,
                double angle, double r0, double r1, Tone tone) {
  Segment s{name, parent, length, angle, r0, r1, Layer::Body, tone};
  s.bone = false, s.along = along, s.offset = offset;
  return s;
}

Build horse() {
  Build b;
  b.colours = {cv::Scalar(40, 85, 150), cv::Scalar(28, 60, 110), cv::Scalar(40, 40, 48), cv::Scalar(25, 35, 60),
               cv::Scalar(200, 215, 230)};
  // The mane along the top of the neck.
  b.before_head.push_back(feature("mane", "poll", 0.05, 0.06, b.neck * 0.9, b.neck_angle, 0.07, 0.045, Tone::Mane));
  return b;
}

Build camel() {
  Build b;
  b.body_r = 0.24, b.leg = 1.3, b.leg_r = 0.8;
  b.neck = 0.75, b.neck_dip = true, b.neck_r = 0.09;
  b.head = 0.42, b.head_angle = 12, b.head_r0 = 0.1, b.head_r1 = 0.075;
  b.ear = 0.05, b.ear_angle = -120, b.ear_r0 = 0.035, b.ear_r1 = 0.015;
  b.tail = 0.45, b.tail_r0 = 0.035, b.tail_r1 = 0.03, b.tail_angle0 = 100, b.tail_angle1 = 92;
  b.paces = true;
  b.colours = {cv::Scalar(95, 160, 205), cv::Scalar(70, 125, 170), cv::Scalar(45, 55, 70), cv::Scalar(55, 95, 135),
               cv::Scalar(170, 205, 230)};
  b.before_head.push_back(feature("hump", "withers", 0.5, 0.14, 0.12, -90, 0.24, 0.17, Tone::Coat));
  b.before_head.back().landmark = true;
  return b;
}

Build goat() {
  Build b;
  b.body_r = 0.27, b.leg = 0.78, b.leg_r = 0.95;
  b.neck = 0.45, b.neck_angle = -52, b.neck_r = 0.1;
  b.head = 0.4, b.head_angle = 60, b.head_r0 = 0.11, b.head_r1 = 0.07;
  b.ear = 0.1, b.ear_angle = 170, b.ear_r0 = 0.04, b.ear_r1 = 0.015; // ears stick out backwards
  b.tail = 0.22, b.tail_r0 = 0.05, b.tail_r1 = 0.025, b.tail_angle0 = -130, b.tail_angle1 = -110;
  b.tail_tone = Tone::Coat;
  b.colours = {cv::Scalar(215, 222, 228), cv::Scalar(165, 175, 185), cv::Scalar(45, 45, 55), cv::Scalar(110, 125, 140),
               cv::Scalar(240, 245, 248)};
  Segment horn_mid{"horn_mid", "poll", 0.17, -118, 0.045, 0.035, Layer::Body, Tone::Mane};
  Segment horn_tip{"horn_tip", "horn_mid", 0.15, -168, 0.035, 0.012, Layer::Body, Tone::Mane};
  Segment beard{"beard_tip", "nose", 0.15, 105, 0.035, 0.012, Layer::Body, Tone::Mane};
  beard.along = 0.75, beard.offset = -0.08; // under the chin
  b.after_head = {horn_mid, horn_tip, beard};
  return b;
}

Build deer() {
  Build b;
  b.body_r = 0.23, b.leg = 1.2, b.leg_r = 0.78;
  b.neck = 0.6, b.neck_angle = -62, b.neck_r = 0.095;
  b.head = 0.42, b.head_angle = 45, b.head_r0 = 0.105, b.head_r1 = 0.065;
  b.ear = 0.12, b.ear_angle = -150, b.ear_r0 = 0.05, b.ear_r1 = 0.015;
  b.tail = 0.16, b.tail_r0 = 0.05, b.tail_r1 = 0.03, b.tail_angle0 = -150, b.tail_angle1 = -120;
  b.tail_tone = Tone::Light;
  b.colours = {cv::Scalar(55, 115, 180), cv::Scalar(40, 85, 140), cv::Scalar(40, 40, 48), cv::Scalar(140, 180, 205),
               cv::Scalar(225, 235, 245)};
  // Branching antlers: a beam sweeping up and back, a tine forward off each of its first two lengths.
  auto antler = [](const std::string& n, const std::string& p, double len, double angle, double r0, double r1) {
    return Segment{n, p, len, angle, r0, r1, Layer::Body, Tone::Mane};
  };
  b.after_head = {antler("antler_mid", "poll", 0.22, -100, 0.03, 0.024),
                  antler("antler_top", "antler_mid", 0.2, -130, 0.024, 0.018),
                  antler("antler_tip", "antler_top", 0.15, -165, 0.018, 0.01),
                  antler("tine_front", "antler_mid", 0.14, -50, 0.02, 0.009),
                  antler("tine_top", "antler_top", 0.13, -85, 0.018, 0.008)};
  return b;
}

// The cats: long low bodies, round heads, long tails, paws.
Build felid() {
  Build b;
  b.body_r = 0.21, b.leg = 0.88, b.leg_r = 0.85;
  b.neck = 0.36, b.neck_angle = -35, b.neck_r = 0.1;
  b.head = 0.3, b.head_angle = 30, b.head_r0 = 0.135, b.head_r1 = 0.08;
  b.ear = 0.06, b.ear_angle = -95, b.ear_r0 = 0.05, b.ear_r1 = 0.02;
  b.tail = 1.0, b.tail_r0 = 0.05, b.tail_r1 = 0.04, b.tail_angle0 = 135, b.tail_angle1 = 215;
  b.tail_tone = Tone::Coat;
  b.paws = true;
  return b;
}

Build panther() {
  Build b = felid();
  b.colours = {cv::Scalar(52, 44, 44), cv::Scalar(32, 28, 28), cv::Scalar(12, 10, 10), cv::Scalar(38, 32, 32),
               cv::Scalar(60, 200, 230)}; // light: the yellow eye
  return b;
}

Build cat() {
  Build b = felid();
  b.body_r = 0.2, b.leg = 0.82, b.leg_r = 0.75;
  b.head = 0.26, b.head_r0 = 0.17, b.head_r1 = 0.075;
  b.ear = 0.1, b.ear_angle = -82, b.ear_r0 = 0.065, b.ear_r1 = 0.01, b.two_ears = true; // pointed
  b.tail_angle0 = 200, b.tail_angle1 = 255;                                             // held up
  b.colours = {cv::Scalar(60, 140, 228), cv::Scalar(40, 100, 178), cv::Scalar(40, 40, 48), cv::Scalar(35, 85, 170),
               cv::Scalar(225, 235, 245)};
  return b;
}

Build lion() {
  Build b = felid();
  b.body_r = 0.27, b.leg = 0.9, b.leg_r = 1.15;
  b.neck = 0.38, b.neck_angle = -40, b.neck_r = 0.13;
  b.head = 0.36, b.head_angle = 35, b.head_r0 = 0.165, b.head_r1 = 0.1;
  b.ear = 0.04, b.ear_r0 = 0.045, b.ear_r1 = 0.03;
  b.tail = 1.0, b.tail_r0 = 0.04, b.tail_r1 = 0.03, b.tail_angle0 = 110, b.tail_angle1 = 150;
  b.colours = {cv::Scalar(85, 165, 215), cv::Scalar(60, 130, 180), cv::Scalar(40, 40, 48), cv::Scalar(30, 75, 135),
               cv::Scalar(200, 225, 240)};
  b.before_head.push_back(feature("mane", "poll", 0.9, 0, 0.1, -60, 0.3, 0.26, Tone::Mane));
  b.after_head.push_back(feature("tuft", "tail_tip", 1, 0, 0.06, b.tail_angle1, 0.065, 0.05, Tone::Mane));
  return b;
}

Build wolf() {
  Build b = felid();
  b.body_r = 0.23, b.leg = 1.0, b.leg_r = 0.85;
  b.neck = 0.42, b.neck_angle = -38, b.neck_r = 0.11;
  b.head = 0.44, b.head_angle = 24, b.head_r0 = 0.14, b.head_r1 = 0.045;                       // a long, narrow muzzle
  b.ear = 0.13, b.ear_angle = -85, b.ear_r0 = 0.07, b.ear_r1 = 0.008, b.two_ears = true;       // tall, pointed
  b.tail = 0.8, b.tail_r0 = 0.07, b.tail_r1 = 0.035, b.tail_angle0 = 140, b.tail_angle1 = 118; // bushy, hanging
  b.colours = {cv::Scalar(128, 130, 135), cv::Scalar(95, 97, 102), cv::Scalar(40, 40, 45), cv::Scalar(170, 175, 180),
               cv::Scalar(215, 220, 225)};
  b.tail_tone = Tone::Coat;
  // The brush: wider in the middle than at either end.
  b.after_head.push_back(feature("brush", "tail_mid", 0.45, 0, 0.42, b.tail_angle0 - 12, 0.1, 0.075, Tone::Coat));
  return b;
}

Build animal_build(const std::string& animal) {
  if (animal == "horse") return horse();
  if (animal == "camel") return camel();
  if (animal == "goat") return goat();
  if (animal == "deer") return deer();
  if (animal == "panther") return panther();
  if (animal == "cat") return cat();
  if (animal == "lion") return lion();
  if (animal == "wolf") return wolf();
  std::string names;
  for (const auto& n : animal_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("unknown animal '" + animal + "' (the generator draws: " + names + ")");
}

} // namespace

std::vector<std::string> animal_names() {
  return {"horse", "camel", "goat", "deer", "panther", "cat", "lion", "wolf"};
}

std::vector<std::pair<std::string, std::string>> paper_pairs() {
  return {{"horse", "camel"}, {"horse", "goat"},   {"horse", "deer"},
          {"panther", "cat"}, {"panther", "lion"}, {"panther", "wolf"}};
}

Anatomy animal_anatomy(const std::string& animal, unsigned seed) {
  const Build b = animal_build(animal);
  if (seed == 0) {
    Anatomy a = build(animal, b, {});
    stand_on_ground(a);
    return a;
  }
  std::mt19937 rng(seed);
  Variation v;
  v.leg = uniform(rng, 0.75, 1.45), v.thick = uniform(rng, 0.75, 1.7), v.neck = uniform(rng, 0.6, 2.0);
  v.head = uniform(rng, 0.8, 1.35);
  v.tail = uniform(rng, 0, 1) < 0.15 ? 0.25 : uniform(rng, 0.5, 1.3);
  Anatomy rest = build(animal, b, v);
  stand_on_ground(rest);
  // A third stand, a third walk, a third gallop, anywhere in the cycle.
  const double kind = uniform(rng, 0, 1), phase = uniform(rng, 0, 1);
  if (kind < 1.0 / 3) return posed(rest, gait_pose(rest, "walk", phase, uniform(rng, 0, 0.5)));
  if (kind < 2.0 / 3) return posed(rest, gait_pose(rest, "walk", phase, uniform(rng, 0.6, 1.3)));
  return posed(rest, gait_pose(rest, "gallop", phase, uniform(rng, 0.6, 1.2)));
}

} // namespace retarget2d
