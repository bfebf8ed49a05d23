#include "retarget2d/motion/corrected_skeleton.h"
#include "retarget2d/motion/node_bends.h"
#include "motion/strip.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace retarget2d;

namespace {

// The shared strip (100 by 20) and a skeleton along its middle: tips at x = 1 and 99, connection nodes at
// its bend (x = 50) and on the stiff right part (x = 80), radius 10.
struct Strip {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  Skeleton skeleton;
};

Strip strip() {
  Strip s;
  mesh_to_matrices(test::strip().base, s.V, s.F);
  const double xs[] = {1, 50, 80, 99};
  for (int n = 0; n < 4; ++n) s.skeleton.nodes.push_back({n, xs[n], 10, n == 0 || n == 3 ? 'E' : 'C', 10});
  for (int b = 0; b < 3; ++b) {
    const int count = static_cast<int>(xs[b + 1] - xs[b]) + 1;
    Skeleton::Bone bone{b, b, b + 1, Eigen::MatrixX2d(count, 2), Eigen::VectorXd::Constant(count, 10)};
    for (int k = 0; k < count; ++k) bone.path.row(k) << xs[b] + k, 10;
    s.skeleton.bones.push_back(bone);
  }
  return s;
}

} // namespace

// The bend at a node is its two sides' relative turn over the frames; the stiff part reads none.
TEST(NodeBends, ABendReadsItsTurnAndAStiffPartNone) {
  const Strip s = strip();
  std::vector<Eigen::MatrixX2d> frames;
  for (int t = 0; t < 8; ++t) frames.push_back(test::bent(s.V, 0.35 * std::sin(t * M_PI / 4)));
  const Eigen::VectorXd bends = node_bends(s.V, s.F, frames, std::vector<bool>(frames.size(), true), s.skeleton);
  EXPECT_TRUE(std::isnan(bends(0)) && std::isnan(bends(3))); // tips have one bone
  EXPECT_NEAR(bends(1), 2 * 0.35 * 180 / M_PI, 1.0);
  EXPECT_LT(bends(2), 0.1);
}

// A connection node on a stiff stretch from a joint to a tip goes, its two bones one; the node at the
// joint stays, and so does everything where no joint bounds the stretch or the node bends.
TEST(CorrectedSkeleton, AStillConnectionNodeBetweenAJointAndATipGoes) {
  const Strip s = strip();
  PartBorder border; // the cut across the strip at the bend
  border.a = 0, border.b = 1, border.point = {50, 10}, border.thickness = 20, border.joint = true;
  border.segments.resize(10, 4);
  for (int k = 0; k < 10; ++k) border.segments.row(k) << 50, 2 * k, 50, 2 * k + 2;
  const Eigen::VectorXd still = Eigen::Vector4d(NAN, 40, 1, NAN), bending = Eigen::Vector4d(NAN, 40, 12, NAN);

  CorrectedSkeleton c{s.skeleton, {-1, 0, -1, -1}};
  drop_still_connections(c, {border}, still);
  ASSERT_EQ(c.skeleton.nodes.size(), 3u);
  EXPECT_EQ(c.joint, (std::vector<int>{-1, 0, -1}));
  ASSERT_EQ(c.skeleton.bones.size(), 2u);
  const Skeleton::Bone& merged = c.skeleton.bones[bones_at(c.skeleton, 3)[0]];
  EXPECT_EQ(merged.from, 1);
  EXPECT_EQ(merged.to, 3);
  EXPECT_EQ(merged.path.rows(), 50);
  EXPECT_EQ(merged.radius.size(), 50);
  EXPECT_DOUBLE_EQ(bone_length(merged), 49.0);

  CorrectedSkeleton bends{s.skeleton, {-1, 0, -1, -1}};
  drop_still_connections(bends, {border}, bending);
  EXPECT_EQ(bends.skeleton.nodes.size(), 4u);
  CorrectedSkeleton unbounded{s.skeleton, {-1, -1, -1, -1}}; // the motion found no joint: it may not have moved
  drop_still_connections(unbounded, {border}, still);
  EXPECT_EQ(unbounded.skeleton.nodes.size(), 4u);
}
