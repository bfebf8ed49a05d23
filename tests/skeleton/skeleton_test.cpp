#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/skeleton/skeleton.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace retarget2d;

TEST(Skeleton, LabelsByDegreeAndWritesTheInterfaceFormat) {
  // A star with one arm bent: centre A, bend C, tips E.
  Skeleton s;
  for (int i = 0; i < 5; ++i) s.nodes.push_back({i, 10.0 * i, 5.0, 'E'});
  auto bone = [&](int a, int b) {
    Skeleton::Bone bn;
    bn.id = static_cast<int>(s.bones.size()), bn.from = a, bn.to = b;
    bn.path.resize(2, 2);
    bn.path << s.nodes[a].x, s.nodes[a].y, s.nodes[b].x, s.nodes[b].y;
    s.bones.push_back(bn);
  };
  bone(0, 1), bone(0, 2), bone(0, 3), bone(3, 4);
  label_by_degree(s);
  EXPECT_EQ(s.nodes[0].label, 'A');
  EXPECT_EQ(s.nodes[3].label, 'C');
  EXPECT_EQ(s.nodes[4].label, 'E');
  const auto j = nlohmann::json::parse(skeleton_to_json(s));
  EXPECT_EQ(j["format"], "retarget2d.skeleton/1");
  EXPECT_EQ(j["nodes"][0]["label"], "A");
  EXPECT_EQ(j["bones"][3]["from"], 3);
  EXPECT_EQ(j["bones"][3]["path"][1][0].get<double>(), 40.0);
}

// Splitting a bone: the new node where asked, the two halves meeting there with their radii, new ids.
TEST(Skeleton, SplitBoneMakesTwoBonesThroughANewConnectionNode) {
  Skeleton s;
  s.nodes = {{0, 0, 0, 'E', 2}, {7, 4, 0, 'E', 2}};
  Skeleton::Bone b{3, 0, 7, Eigen::MatrixX2d(5, 2), Eigen::Vector<double, 5>(1, 2, 3, 4, 5)};
  b.path << 0, 0, 1, 0, 2, 0, 3, 0, 4, 0;
  s.bones = {b};
  const int id = split_bone(s, 0, 2, Eigen::Vector2d(2, 1), 3);
  EXPECT_EQ(id, 8);
  const Skeleton::Node& c = node(s, id);
  EXPECT_EQ(c.label, 'C');
  EXPECT_EQ(Eigen::Vector2d(c.x, c.y), Eigen::Vector2d(2, 1));
  ASSERT_EQ(s.bones.size(), 2u);
  const Skeleton::Bone &first = s.bones[0], &second = s.bones[1];
  EXPECT_EQ(first.id, 3);
  EXPECT_EQ(second.id, 4);
  EXPECT_EQ(std::make_pair(first.from, first.to), std::make_pair(0, 8));
  EXPECT_EQ(std::make_pair(second.from, second.to), std::make_pair(8, 7));
  EXPECT_EQ(first.path.rows(), 3);
  EXPECT_EQ(second.path.rows(), 3);
  EXPECT_EQ(Eigen::Vector2d(first.path.row(2)), Eigen::Vector2d(2, 1));
  EXPECT_EQ(Eigen::Vector2d(second.path.row(0)), Eigen::Vector2d(2, 1));
  EXPECT_EQ(first.radius, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(second.radius, Eigen::Vector3d(3, 4, 5));
  label_by_degree(s);
  EXPECT_EQ(node(s, id).label, 'C');
}
