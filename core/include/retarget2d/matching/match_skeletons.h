#pragma once
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/skeleton/skeleton.h"

#include <string>
#include <utility>
#include <vector>

namespace retarget2d {

struct MatchOptions {
  // Weights of the paper's two cues in each pair's score (method 2.4 step 3): step 1, the angles of the
  // bones leaving the node; step 2, the lengths of the bones joined to it. The viewer's sliders.
  double eta = 0.5, gamma = 0.5;
  // Correspondences given by hand (reference node id, target node id): kept, the rest matched around them.
  std::vector<std::pair<int, int>> fixed;
};

struct NodePair {
  int reference = 0, target = 0; // node ids
  double step1 = 0, step2 = 0;   // the paper's step scores, 1 to 5
  double score = 0;              // eta * step1 + gamma * step2
  double confidence = 0;         // 0 to 1: (step1 + step2) / 10, scaled down where a body plan is unsure
  // The target node is another pair's too: this reference node has none of its own and goes with the
  // nearest matched node of its limb (the heel beside a hoof's toe). The transfer reads only unshared pairs.
  bool shared = false;
};

struct SkeletonMatch {
  std::string matcher = "default"; // or "paper"
  std::vector<NodePair> pairs;
  std::vector<std::pair<int, int>> followers; // unmatched target node id -> the joined target node it follows
  BodyPlan reference_plan, target_plan;       // the default matcher's (empty trunks for the paper's)
  double confidence = 0;                      // mean over pairs
  double measure_c = 0;                       // the paper's eq. 8: sum of scores / (5 * reference nodes)
};

// The default matcher: both skeletons read by one structural model (body_plan: trunk, legs to the ground,
// head beyond the front, tail beyond the back), which decides facing and flips; then the tips role to role
// (head, tail, front and hind feet, in order along the trunk), the trunk's ends, the nodes along each
// matched limb and along the trunk by normalised length, and what is left (ears, horns) by position in the
// body frame within its role. Extra target branches may stay unmatched; they never take a foot, the head or
// the tail. A reference node left over on a matched limb shares the partner of the nearest matched node
// of that limb, and a reference foot left over where the target shows fewer feet at that end (a leg drawn
// behind another) the target's foot nearest it along the trunk (both flagged shared). Throws InputError when a fixed pair names a node that does not exist.
SkeletonMatch match_skeletons(const Skeleton& reference, const Skeleton& target, const MatchOptions& options = {});

} // namespace retarget2d
