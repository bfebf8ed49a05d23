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
