#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// What a node of a quadruped's skeleton is, in one structural model of the whole tree: a trunk between the
// hind and front junctions, legs hanging from it to the ground side, the head beyond the front, the tail
// beyond the back. Decided once for the whole shape, not by summing weighted cues.
enum class Role { Trunk, FrontLeg, HindLeg, Head, Tail, Other };

struct BodyPlan {
  // The trunk as a path of node indices (into skeleton.nodes), hind end first.
  std::vector<int> trunk;
  Eigen::Vector2d hind = Eigen::Vector2d::Zero(), front = Eigen::Vector2d::Zero(); // its two ends
  Eigen::Vector2d down = Eigen::Vector2d::UnitY(); // unit, towards the ground, across the trunk
  std::vector<Role> role;                          // per node
  // The tips the matching is judged by, as node indices (-1 where there is none).
  int head_tip = -1, tail_tip = -1;
  std::vector<int> front_feet, hind_feet; // ordered along the trunk, hind to front
  // Per node: position in the body frame, (along, across): along = 0 at the hind end and 1 at the front
  // end of the trunk, across in trunk lengths towards the ground.
  Eigen::MatrixX2d frame;
  // How sure the plan is, 0 to 1: the margins by which the chosen frame and head side beat the others,
  // times how well it fits a quadruped (two feet at each end, a head, a tail).
  double confidence = 0;
};

// The body plan of a skeleton. Works on any connected skeleton: without two junctions the trunk is its
// longest path and nothing hangs from it.
BodyPlan body_plan(const Skeleton& skeleton);

} // namespace retarget2d
