#include "retarget2d/synth/gait.h"

#include "retarget2d/error.h"

#include <array>
#include <cmath>

namespace retarget2d {
namespace {

struct Gait {
  double duty;  // fraction of the cycle a foot is on the ground
  double swing; // degrees each leg swings either side of its rest angle
  double flex;  // degrees the lower leg folds at the middle of its swing
  double pitch, spine, nod, tail; // degrees the body rocks, the back flexes, the neck nods, the tail swings
  std::array<double, 4> phase;    // when each leg (front near, front far, hind near, hind far) touches down
};

Gait gait(const Anatomy& a, const std::string& name) {
  if (name == "walk") {
    const std::array<double, 4> lateral{0.25, 0.75, 0, 0.5}, pace{0.02, 0.52, 0, 0.5};
    return {0.62, 14, 38, 1, 0, 4, 6, a.paces ? pace : lateral};
  }
  if (name == "gallop") {
    const std::array<double, 4> transverse{0.57, 0.45, 0.12, 0}, rotary{0.5, 0.6, 0.1, 0};
    return a.paws ? Gait{0.36, 26, 60, 4, 9, 6, 14, rotary} : Gait{0.38, 24, 60, 5, 3, 9, 14, transverse};
  }
  throw InputError("unknown gait '" + name + "' (the generator animates: walk, gallop)");
}

} // namespace

std::vector<std::string> gait_names() {
  return {"walk", "gallop"};
}

Pose gait_pose(const Anatomy& a, const std::string& name, double phase, double amplitude) {
  const Gait g = gait(a, name);
  const double cycle = 2 * M_PI * (phase - std::floor(phase));
  Pose p;
  p.pitch = amplitude * g.pitch * std::sin(cycle);
  p.bend["withers"] = amplitude * g.spine * std::sin(cycle + M_PI / 2);
  // Walking animals nod twice a cycle, once per front foot; galloping ones once, with the front legs.
  const double nod = amplitude * g.nod * (name == "walk" ? std::sin(2 * cycle) : std::sin(cycle + M_PI / 2));
  p.bend["poll"] = nod, p.bend["nose"] = -0.5 * nod;
  p.bend["tail_mid"] = amplitude * g.tail * std::sin(cycle);
  p.bend["tail_tip"] = amplitude * g.tail * std::sin(cycle - 1);

  const std::array<std::string, 4> legs{"front_near", "front_far", "hind_near", "hind_far"};
  for (int leg = 0; leg < 4; ++leg) {
    // u: -1 at touch-down (leg forward) to +1 at lift-off (leg back) over the stance, and back over the
    // swing; f: 0 in stance, rising to 1 mid-swing, when the foot is lifted.
    double t = phase + g.phase[leg];
    t -= std::floor(t);
    double u, f = 0;
    if (t < g.duty) {
      u = -std::cos(M_PI * t / g.duty);
    } else {
      const double s = (t - g.duty) / (1 - g.duty);
      u = std::cos(M_PI * s), f = std::pow(std::sin(M_PI * s), 2);
    }
    const double swing = amplitude * g.swing * u, flex = amplitude * g.flex * f;
    const std::string& id = legs[leg];
    const double foot = a.paws ? 0.5 : 0.3; // paws droop more than hooves when lifted
    if (leg < 2) {
      p.bend["shoulder_" + id] = 0.7 * swing;
      p.bend["elbow_" + id] = 0.3 * swing - 0.25 * flex; // the forearm reaches forward
      p.bend["knee_" + id] = flex;                         // the cannon folds back under it
      p.bend["foot_" + id] = foot * flex;
    } else {
      p.bend["stifle_" + id] = 0.8 * swing - 0.3 * flex; // the thigh comes forward
      p.bend["hock_" + id] = 0.2 * swing + 0.6 * flex;
      p.bend["fetlock_" + id] = -flex; // the hock folds the cannon forward and up
      p.bend["foot_" + id] = 0.8 * foot * flex;
    }
  }
  return p;
}

} // namespace retarget2d
