#include "retarget2d/synth/character.h"

#include "retarget2d/error.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

namespace retarget2d {
namespace {

using Layer = Anatomy::Layer;
using Tone = Anatomy::Tone;

// Drawing happens at this many times the output size, then is averaged down: anti-aliased edges.
constexpr int kSupersample = 4;
// Outline width, in body lengths.
constexpr double kOutline = 0.018;

// Uniform in [lo, hi) from mt19937 bits alone, so the same seed draws the same character with any
// standard library (std::uniform_real_distribution is implementation-defined).
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (rng() >> 8) * (1.0 / (1 << 24));
}

// One leg: upper, middle and lower segments plus a hoof, hanging from `root`.
void add_leg(Anatomy& a, const std::string& root, const std::string& id, const std::array<std::string, 3>& joints,
             const std::array<double, 4>& lengths, const std::array<double, 4>& angles,
             const std::array<double, 5>& radii, Layer layer) {
  const Tone tone = layer == Layer::Far ? Tone::Shade : Tone::Coat;
  std::string parent = root;
  for (int i = 0; i < 3; ++i) {
    const std::string name = joints[i] + "_" + id;
    a.segments.push_back({name, parent, lengths[i], angles[i], radii[i], radii[i + 1], layer, tone});
    parent = name;
  }
  a.segments.push_back({"hoof_" + id, parent, lengths[3], angles[3], radii[3], radii[4], layer, tone});
}

Anatomy horse(std::mt19937* rng) {
  auto v = [&](double lo, double hi) { return rng ? uniform(*rng, lo, hi) : 1.0; };
  const double leg = v(0.75, 1.45), thick = v(0.75, 1.7), neck = v(0.6, 2.0), head = v(0.8, 1.35);
  const double tail = rng && uniform(*rng, 0, 1) < 0.15 ? 0.25 : v(0.5, 1.3);
  const double gait = rng ? uniform(*rng, -1, 1) : 0; // -1 .. 1: legs gathered under to stretched out
  Anatomy a;
  a.animal = "horse";
  a.coat = cv::Scalar(40, 85, 150), a.shade = cv::Scalar(28, 60, 110), a.dark = cv::Scalar(40, 40, 48);
  a.mane = cv::Scalar(25, 35, 60);
  const double body_r = 0.25 * thick;
  a.segments.push_back({"withers", "hip", 1.0, -3, body_r, body_r * 1.05, Layer::Body, Tone::Coat});
  a.segments.push_back({"tail_root", "hip", 0.16, 200, body_r * 0.85, 0.055, Layer::Body, Tone::Coat});
  a.segments.push_back({"tail_mid", "tail_root", 0.3 * tail, 115, 0.06, 0.055, Layer::Body, Tone::Mane});
  a.segments.push_back({"tail_tip", "tail_mid", 0.3 * tail, 100, 0.055, 0.035, Layer::Body, Tone::Mane});
  a.segments.push_back(
      {"poll", "withers", 0.62 * neck, -58, body_r * 0.8, 0.11 * std::sqrt(thick), Layer::Body, Tone::Coat});
  a.segments.push_back({"nose", "poll", 0.5 * head, 48, 0.12 * head, 0.085 * head, Layer::Body, Tone::Coat});
  a.segments.push_back({"ear_tip", "poll", 0.15 * head, -105, 0.045 * head, 0.012, Layer::Body, Tone::Shade});
  const double legr = std::sqrt(thick);
  for (const Layer layer : {Layer::Far, Layer::Near}) {
    // Far legs stand a step apart from the near ones, so all four show in side view.
    const double spread = layer == Layer::Far ? -1 : 1;
    const double fswing = (14 * gait + 7) * spread, hswing = -(14 * gait + 7) * spread;
    add_leg(a, "withers", std::string("front_") + (layer == Layer::Far ? "far" : "near"), {"shoulder", "elbow", "knee"},
            {0.24, 0.28 * leg, 0.3 * leg, 0.36 * leg}, {100 + fswing, 95 + fswing, 90 + fswing, 90 + 0.5 * fswing},
            {0.15 * legr, 0.11 * legr, 0.065 * legr, 0.055 * legr, 0.06 * legr}, layer);
    add_leg(a, "hip", std::string("hind_") + (layer == Layer::Far ? "far" : "near"), {"stifle", "hock", "fetlock"},
            {0.38 * leg, 0.36 * leg, 0.34 * leg, 0.08}, {72 + hswing, 118 + hswing, 88 + hswing, 80 + hswing},
            {0.17 * legr, 0.1 * legr, 0.065 * legr, 0.055 * legr, 0.06 * legr}, layer);
  }
  return a;
}

bool is_hoof(const std::string& joint) {
  return joint.rfind("hoof_", 0) == 0;
}

// Positions of every joint, body lengths, with the hip at the origin.
std::map<std::string, Eigen::Vector2d> forward_kinematics(const Anatomy& a) {
  std::map<std::string, Eigen::Vector2d> p{{"hip", Eigen::Vector2d::Zero()}};
  for (const auto& s : a.segments) {
    const double t = s.angle * M_PI / 180;
    p[s.name] = p.at(s.parent) + s.length * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  return p;
}

// A tapered capsule: circles at both ends joined by the quadrilateral of their outer tangents.
void capsule(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, double ra, double rb, const cv::Scalar& c) {
  constexpr int kShift = 3;
  auto P = [](const cv::Point2d& q) {
    return cv::Point(static_cast<int>(std::lround(q.x * (1 << kShift))),
                     static_cast<int>(std::lround(q.y * (1 << kShift))));
  };
  cv::circle(img, P(a), static_cast<int>(std::lround(ra * (1 << kShift))), c, cv::FILLED, cv::LINE_8, kShift);
  cv::circle(img, P(b), static_cast<int>(std::lround(rb * (1 << kShift))), c, cv::FILLED, cv::LINE_8, kShift);
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len <= std::abs(ra - rb)) return;
  const cv::Point2d u = d / len, n(-u.y, u.x);
  const double s = (ra - rb) / len, c2 = std::sqrt(1 - s * s); // tangent points lean towards the larger end
  const cv::Point2d na = n * c2 + u * s;
  const cv::Point2d nb(-n.x * c2 + u.x * s, -n.y * c2 + u.y * s);
  const std::vector<cv::Point> quad{P(a + na * ra), P(b + na * rb), P(b + nb * rb), P(a + nb * ra)};
  cv::fillConvexPoly(img, quad, c, cv::LINE_8, kShift);
}

// Lengthens each leg's last segment so every hoof stands on one ground line: the lowest hoof's.
void stand_on_ground(Anatomy& a) {
  const auto p = forward_kinematics(a);
  double ground = -INFINITY;
  for (const auto& s : a.segments)
    if (is_hoof(s.name)) ground = std::max(ground, p.at(s.name).y() + s.r1);
  for (auto& s : a.segments) {
    const double down = std::sin(s.angle * M_PI / 180);
    if (is_hoof(s.name) && down > 0.5) s.length += (ground - p.at(s.name).y() - s.r1) / down;
  }
}

} // namespace

std::vector<std::string> animal_names() {
  return {"horse"};
}

Anatomy animal_anatomy(const std::string& animal, unsigned seed) {
  std::mt19937 rng(seed);
  if (animal == "horse") {
    Anatomy a = horse(seed ? &rng : nullptr);
    stand_on_ground(a);
    return a;
  }
  throw InputError("unknown animal '" + animal + "' (the generator draws: horse)");
}

DrawnCharacter draw_character(const Anatomy& a, int width) {
  const auto body = forward_kinematics(a);
  // Bounding box of every capsule with its outline, in body lengths.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& s : a.segments)
    for (const auto& [q, r] : {std::pair{body.at(s.parent), s.r0}, std::pair{body.at(s.name), s.r1}}) {
      lo = lo.cwiseMin(q - Eigen::Vector2d::Constant(r + kOutline));
      hi = hi.cwiseMax(q + Eigen::Vector2d::Constant(r + kOutline));
    }
  const double margin = 0.04 * (hi.x() - lo.x());
  lo -= Eigen::Vector2d::Constant(margin), hi += Eigen::Vector2d::Constant(margin);
  const double scale = width / (hi.x() - lo.x());
  const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) * scale));
  auto px = [&](const Eigen::Vector2d& q) -> Eigen::Vector2d { return (q - lo) * scale; };

  const int S = kSupersample;
  cv::Mat colour(height * S, width * S, CV_8UC3, a.dark), alpha(height * S, width * S, CV_8U, cv::Scalar(0));
  auto tone = [&](Tone t) {
    return t == Tone::Coat ? a.coat : t == Tone::Shade ? a.shade : t == Tone::Dark ? a.dark : a.mane;
  };
  for (const Layer layer : {Layer::Far, Layer::Body, Layer::Near}) {
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& s : a.segments) {
        if (s.layer != layer) continue;
        const Eigen::Vector2d p = px(body.at(s.parent)) * S, q = px(body.at(s.name)) * S;
        const double grow = pass == 0 ? kOutline * scale * S : 0;
        capsule(colour, {p.x(), p.y()}, {q.x(), q.y()}, s.r0 * scale * S + grow, s.r1 * scale * S + grow,
                pass == 0 ? a.dark : tone(s.tone));
        if (pass == 1 && is_hoof(s.name)) { // the hoof itself: the last stretch of the leg, dark
          const Eigen::Vector2d top = q + (p - q).normalized() * 0.07 * scale * S;
          capsule(colour, {top.x(), top.y()}, {q.x(), q.y()}, s.r1 * scale * S, s.r1 * 1.1 * scale * S, a.dark);
        }
        if (pass == 0)
          capsule(alpha, {p.x(), p.y()}, {q.x(), q.y()}, s.r0 * scale * S + grow, s.r1 * scale * S + grow, 255);
      }
  }
  // An eye, and light from above: a soft vertical gradient over the whole character.
  const Eigen::Vector2d poll = px(body.at("poll")), nose = px(body.at("nose"));
  const Eigen::Vector2d eye = (poll + 0.3 * (nose - poll)) * S;
  cv::circle(colour, cv::Point(static_cast<int>(eye.x()), static_cast<int>(eye.y())),
             static_cast<int>(0.022 * scale * S), cv::Scalar(20, 20, 20), cv::FILLED, cv::LINE_AA);
  for (int r = 0; r < colour.rows; ++r) {
    const double f = 1.12 - 0.3 * r / colour.rows;
    cv::Mat row = colour.row(r);
    row.convertTo(row, -1, f);
  }
  cv::Mat small_colour, small_alpha;
  cv::resize(colour, small_colour, {width, height}, 0, 0, cv::INTER_AREA);
  cv::resize(alpha, small_alpha, {width, height}, 0, 0, cv::INTER_AREA);
  DrawnCharacter out;
  cv::Mat channels[4];
  cv::split(small_colour, channels);
  channels[3] = small_alpha;
  cv::merge(channels, 4, out.image);

  // Ground truth: joints, skeleton, landmarks, all in output pixels.
  std::map<std::string, int> id;
  for (const auto& [name, q] : body) out.joints[name] = px(q);
  auto node = [&](const std::string& name) {
    auto [it, added] = id.try_emplace(name, static_cast<int>(id.size()));
    if (added) out.skeleton.nodes.push_back({it->second, out.joints[name].x(), out.joints[name].y(), 'E'});
    return it->second;
  };
  for (const auto& s : a.segments) {
    Skeleton::Bone b;
    b.id = static_cast<int>(out.skeleton.bones.size());
    b.from = node(s.parent), b.to = node(s.name);
    b.path.resize(2, 2);
    b.path.row(0) = out.joints[s.parent].transpose(), b.path.row(1) = out.joints[s.name].transpose();
    out.skeleton.bones.push_back(b);
  }
  label_by_degree(out.skeleton);
  // Tips: the far end of the drawn capsule along its segment (hooves: straight down, where they stand).
  auto tip = [&](const std::string& name) {
    for (const auto& s : a.segments)
      if (s.name == name) {
        const double t = s.angle * M_PI / 180;
        const bool hoof = is_hoof(name);
        const Eigen::Vector2d dir = hoof ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(std::cos(t), std::sin(t));
        return px(body.at(name) + (s.r1 + kOutline) * dir);
      }
    throw std::logic_error("no segment " + name);
  };
  out.head_tip = tip("nose"), out.tail_tip = tip("tail_tip");
  out.front_hooves = {tip("hoof_front_near"), tip("hoof_front_far")};
  out.hind_hooves = {tip("hoof_hind_near"), tip("hoof_hind_far")};
  out.ear_tips = {tip("ear_tip")};
  return out;
}

std::string landmarks_to_json(const DrawnCharacter& c) {
  auto pt = [](const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); };
  auto pts = [&](const std::vector<Eigen::Vector2d>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : v) a.push_back(pt(p));
    return a;
  };
  nlohmann::json joints = nlohmann::json::object();
  for (const auto& [name, p] : c.joints) joints[name] = pt(p);
  return nlohmann::json{{"format", "retarget2d.landmarks/1"},
                        {"width", c.image.cols},
                        {"height", c.image.rows},
                        {"facing", "right"},
                        {"head_tip", pt(c.head_tip)},
                        {"tail_tip", pt(c.tail_tip)},
                        {"front_hooves", pts(c.front_hooves)},
                        {"hind_hooves", pts(c.hind_hooves)},
                        {"extras", {{"ear_tips", pts(c.ear_tips)}}},
                        {"joints", joints}}
      .dump(1);
}

} // namespace retarget2d
