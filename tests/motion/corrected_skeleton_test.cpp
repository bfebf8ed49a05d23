#include "retarget2d/motion/bending_connections.h"
#include "retarget2d/motion/corrected_skeleton.h"
#include "retarget2d/motion/node_bends.h"
#include "motion/strip.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace retarget2d;

namespace {

// The shared strip (100 by 20) and a skeleton along its middle: tips at x = 1 and 99, connection nodes at
// its bend (x = 50) and on the stiff right part (x = `loose`, 80 unless given), radius 10.
struct Strip {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  Skeleton skeleton;
};

Strip strip(double loose = 80) {
  Strip s;
  mesh_to_matrices(test::strip().base, s.V, s.F);
  const double xs[] = {1, 50, loose, 99};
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

  // A node beside the joint reads the joint's bend: within 1.5 radii it goes however much it bends, further
  // off it stays.
  for (const double x : {63.0, 70.0}) {
    CorrectedSkeleton beside{strip(x).skeleton, {-1, 0, -1, -1}};
    drop_still_connections(beside, {border}, bending);
    EXPECT_EQ(beside.skeleton.nodes.size(), x < 65 ? 3u : 4u) << x;
  }
}

// A bend the parts left whole gets a connection node at it; a stiff strip none, a bend with a node none more.
TEST(CorrectedSkeleton, ABendAlongABoneGetsAConnectionNode) {
  const Strip s = strip();
  std::vector<Eigen::MatrixX2d> bending, stiff;
  for (int t = 0; t < 8; ++t) {
    bending.push_back(test::bent(s.V, 0.35 * std::sin(t * M_PI / 4)));
    stiff.push_back(s.V + Eigen::MatrixX2d::Constant(s.V.rows(), 2, 0.5 * t)); // moved, never bent
  }
  const std::vector<bool> used(bending.size(), true);
  // Tip to tip in one bone.
  Skeleton one;
  one.nodes = {s.skeleton.nodes[0], s.skeleton.nodes[3]};
  Skeleton::Bone bone{0, 0, 3, Eigen::MatrixX2d(99, 2), Eigen::VectorXd::Constant(99, 10)};
  for (int k = 0; k < 99; ++k) bone.path.row(k) << 1 + k, 10;
  one.bones = {bone};

  CorrectedSkeleton c{one, {-1, -1}};
  add_bending_connections(c, {}, s.V, s.F, bending, used);
  ASSERT_EQ(c.skeleton.nodes.size(), 3u);
  const Skeleton::Node& added = c.skeleton.nodes[2];
  EXPECT_EQ(added.label, 'C');
  EXPECT_NEAR(added.x, 50, 1.0);
  EXPECT_EQ(c.joint, (std::vector<int>{-1, -1, CorrectedSkeleton::bend}));
  ASSERT_EQ(c.skeleton.bones.size(), 2u);
  EXPECT_DOUBLE_EQ(bone_length(c.skeleton.bones[0]) + bone_length(c.skeleton.bones[1]), 98.0);
  EXPECT_EQ(bones_at(c.skeleton, added.id).size(), 2u);

  CorrectedSkeleton straight{one, {-1, -1}};
  add_bending_connections(straight, {}, s.V, s.F, stiff, used);
  EXPECT_EQ(straight.skeleton.nodes.size(), 2u);
  CorrectedSkeleton noded{s.skeleton, {-1, -1, -1, -1}}; // the bend has its node already
  add_bending_connections(noded, {}, s.V, s.F, bending, used);
  EXPECT_EQ(noded.skeleton.nodes.size(), 4u);
}

// A joint read twice, between one part and the two halves of a region a seam splits, is one joint: the
// junction goes to the reads' mean weighted by turn and takes both. A read of other parts, and one further
// than half the node's reach, stay apart.
TEST(CorrectedSkeleton, AJointReadTwiceAcrossASeamIsOneJoint) {
  Skeleton s; // a junction at the origin, radius 20, and three tips
  s.nodes = {{0, 0, 0, 'A', 20}, {1, -50, 0, 'E', 5}, {2, 50, 0, 'E', 5}, {3, 0, 50, 'E', 5}};
  for (int b = 0; b < 3; ++b) {
    const Eigen::Vector2d end(s.nodes[b + 1].x, s.nodes[b + 1].y);
    Skeleton::Bone bone{b, 0, b + 1, Eigen::MatrixX2d(51, 2), Eigen::VectorXd::Constant(51, 10)};
    for (int k = 0; k <= 50; ++k) bone.path.row(k) = (k / 50.0) * end.transpose();
    s.bones.push_back(bone);
  }
  const auto border = [](int a, int b, double x, double y, double turn, bool joint) {
    PartBorder p;
    p.a = a, p.b = b, p.point = {x, y}, p.thickness = 40, p.turn = turn, p.joint = joint;
    return p;
  };
  const std::vector<PartBorder> borders = {
      border(1, 2, 4, 0, 30, true),    // the nearest read: part 1 against part 2
      border(0, 1, -6, 0, 10, true),   // part 1 against part 0, which a seam joins to part 2
      border(0, 2, 0, -30, 0, false),  // the seam
      border(1, 3, 0, 8, 40, true),    // part 1 against part 3: another joint
      border(1, 4, 0, -15, 20, true),  // part 1 against part 4, seamed to 2 too, but 15 from the node
      border(2, 4, 30, -30, 0, false), // that seam
  };
  const Eigen::VectorXd areas = Eigen::VectorXd::Constant(5, 1e6);
  const CorrectedSkeleton c = corrected_skeleton(s, borders, areas);
  ASSERT_EQ(c.skeleton.nodes.size(), 4u); // nothing added: the other joints lie at the junction
  EXPECT_EQ(c.joint[0], 0);
  EXPECT_NEAR(c.skeleton.nodes[0].x, (30 * 4 + 10 * -6) / 40.0, 1e-9);
  EXPECT_NEAR(c.skeleton.nodes[0].y, 0, 1e-9);
  EXPECT_NEAR(c.skeleton.bones[0].path(0, 0), 1.5, 1e-9); // the bones start where the node went

  std::vector<PartBorder> unseamed = borders;
  unseamed[2].joint = unseamed[5].joint = true, unseamed[2].turn = unseamed[5].turn = 1; // no seams: no pool
  EXPECT_NEAR(corrected_skeleton(s, unseamed, areas).skeleton.nodes[0].x, 4, 1e-9);
}

// A bone that slips from one of a joint's parts into a part moving with the other, across a border shorter
// than the joint's limb is thick, crosses that joint: it takes it within its full radius, not half of it.
TEST(CorrectedSkeleton, ABoneSlippingIntoAPartMovingWithAJointsOtherSideCrossesIt) {
  Skeleton s; // tip to tip along y = 0, radius 20
  s.nodes = {{0, 0, 0, 'E', 5}, {1, 100, 0, 'E', 5}};
  Skeleton::Bone bone{0, 0, 1, Eigen::MatrixX2d(101, 2), Eigen::VectorXd::Constant(101, 20)};
  for (int k = 0; k <= 100; ++k) bone.path.row(k) << k, 0;
  s.bones = {bone};
  const auto border = [](int a, int b, double length, double turn, bool joint, Eigen::RowVector4d segment) {
    PartBorder p;
    p.a = a, p.b = b, p.length = length, p.thickness = 40, p.turn = turn, p.joint = joint;
    p.point = (segment.head<2>() + segment.tail<2>()).transpose() / 2;
    p.segments = segment;
    return p;
  };
  std::vector<PartBorder> borders = {
      border(1, 2, 40, 20, true, {30, 15, 70, 15}), // the joint (the stifle), 15 beside the bone
      border(1, 3, 6, 25, false, {48, -3, 48, 3}),  // what the bone crosses: a short border into part 3
      border(2, 3, 50, 5, false, {70, 15, 70, 60}), // parts 2 and 3 move together
  };
  const Eigen::VectorXd areas = Eigen::VectorXd::Constant(4, 1e6);
  const CorrectedSkeleton c = corrected_skeleton(s, borders, areas);
  ASSERT_EQ(c.skeleton.nodes.size(), 3u);
  EXPECT_EQ(c.joint[2], 0);
  EXPECT_NEAR(c.skeleton.nodes[2].x, 50, 1e-9);
  EXPECT_NEAR(c.skeleton.nodes[2].y, 15, 1e-9);

  std::vector<PartBorder> turning = borders; // parts 2 and 3 turn against each other as much as a joint
  turning[2].turn = 20;
  EXPECT_EQ(corrected_skeleton(s, turning, areas).skeleton.nodes.size(), 2u);
  std::vector<PartBorder> seam = borders; // a border as long as the limb is thick is a seam, not a slip
  seam[1].length = 40;
  EXPECT_EQ(corrected_skeleton(s, seam, areas).skeleton.nodes.size(), 2u);
}
