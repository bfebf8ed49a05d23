#include "retarget2d/transfer/reference_joints.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace retarget2d;

namespace {

// A straight bone sampled every pixel, of half-thickness r.
Skeleton::Bone straight(int id, const Skeleton::Node& a, const Skeleton::Node& b, double r) {
  Skeleton::Bone bone;
  bone.id = id, bone.from = a.id, bone.to = b.id;
  const int n = static_cast<int>(std::hypot(b.x - a.x, b.y - a.y)) + 1;
  bone.path.resize(n, 2);
  bone.radius = Eigen::VectorXd::Constant(n, r);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    bone.path.row(i) << a.x + t * (b.x - a.x), a.y + t * (b.y - a.y);
  }
  return bone;
}

// A limb: junction, then the given inner nodes, then the end, straight down from (0, 0) to (0, length).
Skeleton limb(const std::vector<double>& inner, double length, double r) {
  Skeleton s;
  s.nodes.push_back({0, 0, 0, 'A', r});
  for (size_t k = 0; k < inner.size(); ++k) s.nodes.push_back({static_cast<int>(k + 1), 0, inner[k], 'C', r});
  s.nodes.push_back({static_cast<int>(inner.size() + 1), 0, length, 'E', r});
  for (size_t k = 0; k + 1 < s.nodes.size(); ++k)
    s.bones.push_back(straight(static_cast<int>(k), s.nodes[k], s.nodes[k + 1], r));
  return s;
}

} // namespace

TEST(WithReferenceJoints, AJointTheTargetLacksGetsANodeAtTheSameShareOfTheLimb) {
  // The reference's limb bends at a motion joint a quarter of the way down; the target's limb, twice as
  // long, has no node there.
  const Skeleton reference = limb({25}, 100, 3), target = limb({}, 200, 5);
  SkeletonMatch match;
  match.pairs = {{0, 0}, {2, 1}}; // junction to junction, end to end; the joint unmatched
  std::vector<LegStem> stems;
  const Skeleton out = with_reference_joints(target, reference, {-1, 0, -1}, match, stems);
  ASSERT_EQ(out.nodes.size(), 3u);
  ASSERT_EQ(out.bones.size(), 2u);
  const Skeleton::Node& added = out.nodes.back();
  EXPECT_EQ(added.label, 'C');
  EXPECT_NEAR(added.y, 50, 1.5);
  EXPECT_EQ(added.radius, 5);
  // The bone is split there, both pieces ending at the new node, their paths meeting at it.
  int at_new = 0;
  for (const auto& b : out.bones) {
    at_new += b.from == added.id || b.to == added.id;
    EXPECT_EQ(b.path.rows(), b.radius.size());
  }
  EXPECT_EQ(at_new, 2);
}

TEST(WithReferenceJoints, NothingIsAddedWhereTheTargetHasANodeOrTheJointIsMatched) {
  const Skeleton reference = limb({25}, 100, 3);
  std::vector<LegStem> stems;
  SkeletonMatch match;
  match.pairs = {{0, 0}, {2, 2}};
  // A target node within two half-thicknesses of where the joint would go.
  EXPECT_EQ(with_reference_joints(limb({58}, 200, 5), reference, {-1, 0, -1}, match, stems).nodes.size(), 3u);
  // Not a motion joint.
  EXPECT_EQ(with_reference_joints(limb({150}, 200, 5), reference, {-1, -1, -1}, match, stems).nodes.size(), 3u);
  // Matched to a target node of its own.
  match.pairs.push_back({1, 1});
  EXPECT_EQ(with_reference_joints(limb({150}, 200, 5), reference, {-1, 0, -1}, match, stems).nodes.size(), 3u);
}
