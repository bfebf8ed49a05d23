#include "retarget2d/error.h"
#include "retarget2d/io/skeleton_json.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

void expect_error(const std::string& text, const std::string& says) {
  try {
    skeleton_from_json(text, "given.json");
    ADD_FAILURE() << "no error for " << text;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("given.json: ", 0), 0u) << what;
    EXPECT_NE(what.find(says), std::string::npos) << what;
  }
}

const std::string kHead = R"({"format": "retarget2d.skeleton/1", )";

} // namespace

TEST(SkeletonJson, RoundTripsWithThicknessAndLength) {
  Skeleton s;
  s.nodes = {{0, 10, 20, 'E', 3}, {1, 40, 20, 'A', 5}, {2, 40, 60, 'E', 0}};
  Skeleton::Bone a;
  a.id = 0, a.from = 0, a.to = 1;
  a.path.resize(3, 2);
  a.path << 10, 20, 25, 22, 40, 20;
  a.radius.resize(3);
  a.radius << 3, 4, 5;
  Skeleton::Bone b;
  b.id = 1, b.from = 1, b.to = 2;
  b.path.resize(2, 2);
  b.path << 40, 20, 40, 60;
  s.bones = {a, b};
  const Skeleton back = skeleton_from_json(skeleton_to_json(s), "x");
  ASSERT_EQ(back.nodes.size(), 3u);
  EXPECT_EQ(back.nodes[1].label, 'A');
  EXPECT_DOUBLE_EQ(back.nodes[0].radius, 3);
  ASSERT_EQ(back.bones[0].radius.size(), 3);
  EXPECT_DOUBLE_EQ(back.bones[0].radius(1), 4);
  EXPECT_EQ(back.bones[1].radius.size(), 0);
  EXPECT_DOUBLE_EQ(bone_length(back.bones[1]), 40);
}

TEST(SkeletonJson, AHandMadeSkeletonNeedsNoPaths) {
  const Skeleton s = skeleton_from_json(
      kHead + R"("nodes": [{"id": 7, "x": 0, "y": 0}, {"id": 9, "x": 3, "y": 4}], "bones": [{"from": 7, "to": 9}]})",
      "x");
  ASSERT_EQ(s.bones.size(), 1u);
  EXPECT_DOUBLE_EQ(bone_length(s.bones[0]), 5);
  EXPECT_EQ(s.nodes[0].label, 'E');
}

TEST(SkeletonJson, MalformedSkeletonsNameTheProblem) {
  expect_error("{not json", "not JSON");
  expect_error(R"({"format": "retarget2d.match/1", "nodes": [], "bones": []})", "not a retarget2d.skeleton/1");
  expect_error(kHead + R"("nodes": [], "bones": []})", "no nodes");
  expect_error(kHead + R"("nodes": [{"id": 0, "x": 0, "y": 0}, {"id": 0, "x": 1, "y": 1}], "bones": []})",
               "two nodes have id 0");
  expect_error(kHead + R"("nodes": [{"id": 0, "x": "a", "y": 0}], "bones": []})", "node 0 x is not a finite number");
  expect_error(kHead + R"("nodes": [{"id": 0, "x": 0, "y": 0, "label": "Q"}], "bones": []})", "label 'Q'");
  expect_error(kHead + R"("nodes": [{"id": 0, "x": 0, "y": 0}], "bones": [{"from": 0, "to": 3}]})",
               "node 3, which does not exist");
  expect_error(kHead + R"("nodes": [{"id": 0, "x": 0, "y": 0}, {"id": 1, "x": 5, "y": 0}], "bones": []})",
               "not connected: node 1");
}

TEST(SkeletonJson, PointsMustLieOnTheCharacter) {
  cv::Mat mask(100, 100, CV_8U, cv::Scalar(0));
  mask(cv::Rect(20, 20, 60, 60)).setTo(255);
  const Skeleton inside = skeleton_from_json(
      kHead +
          R"("nodes": [{"id": 0, "x": 30, "y": 30}, {"id": 1, "x": 70, "y": 79}], "bones": [{"from": 0, "to": 1}]})",
      "s");
  EXPECT_NO_THROW(check_inside(inside, mask, 2, "s"));
  const Skeleton outside = skeleton_from_json(
      kHead +
          R"("nodes": [{"id": 0, "x": 30, "y": 30}, {"id": 1, "x": 95, "y": 50}], "bones": [{"from": 0, "to": 1}]})",
      "s");
  EXPECT_THROW(check_inside(outside, mask, 2, "s"), InputError);
  EXPECT_NO_THROW(check_inside(outside, mask, 20, "s"));
}
