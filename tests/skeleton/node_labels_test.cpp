#include "retarget2d/skeleton/node_labels.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

Skeleton::Bone bone(int id, int from, int to, std::initializer_list<Eigen::RowVector2d> pts) {
  Skeleton::Bone b;
  b.id = id, b.from = from, b.to = to;
  b.path.resize(static_cast<Eigen::Index>(pts.size()), 2);
  int i = 0;
  for (const auto& p : pts) b.path.row(i++) = p;
  return b;
}

// A T: junction 0 at the origin with three arms of length 100; arm 1 bends at node 1 (a connection) and
// goes on to node 4. Node 5 is a second junction 12 away from node 0 on a short stub, inside its circle.
Skeleton tee() {
  Skeleton s;
  s.nodes = {
      {0, 0, 0, 'E', 10}, {1, 100, 0, 'E', 10}, {2, -100, 0, 'E', 10}, {3, 0, 100, 'E', 10}, {4, 100, 100, 'E', 10}};
  s.bones = {bone(0, 0, 1, {{0, 0}, {50, 0}, {100, 0}}), bone(1, 0, 2, {{0, 0}, {-100, 0}}),
             bone(2, 0, 3, {{0, 0}, {0, 50}, {0, 100}}), bone(3, 1, 4, {{100, 0}, {100, 100}})};
  return s;
}

} // namespace

TEST(NodeLabels, CircleTestCountsTheLinesCrossingIt) {
  Skeleton s = tee();
  label_by_circles(s, 1.5, 1);
  EXPECT_EQ(s.nodes[0].label, 'A');
  EXPECT_EQ(s.nodes[1].label, 'C');
  EXPECT_EQ(s.nodes[2].label, 'E');
  EXPECT_EQ(s.nodes[4].label, 'E');
  // A line of another bone passing through a node's circle counts too: an end node 5 placed 10 from the
  // middle of arm 2 sees arm 2 cross its circle twice, and its own bone once.
  s.nodes.push_back({5, 10, 50, 'E', 10});
  s.bones.push_back(bone(4, 5, 3, {{10, 50}, {10, 100}, {0, 100}}));
  label_by_circles(s, 1.5, 1);
  EXPECT_EQ(s.nodes[5].label, 'A');
}

TEST(NodeLabels, LeavingAnglesAreFourQuadrantInImageAxes) {
  const Skeleton s = tee();
  std::vector<double> a = leaving_angles(s, 0, 1.5, 1);
  std::sort(a.begin(), a.end());
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR(a[0], 0, 1e-9);   // towards +x
  EXPECT_NEAR(a[1], 90, 1e-9);  // down the image
  EXPECT_NEAR(a[2], 180, 1e-9); // towards -x
  EXPECT_NEAR(bone_length(s.bones[0]), 100, 1e-12);
}
