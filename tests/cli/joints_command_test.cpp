#include "retarget2d/io/sequence_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

TEST(CliJoints, WritesJointsWithTheCorrectedSkeletonAndEveryFrame) {
  test::TempDir tmp;
  const std::string motion = std::string(RETARGET2D_SOURCE_DIR) + "/data/motions/horse-walk";
  const auto r =
      test::run_cli("joints '" + motion + "' -o " + tmp.file("j.json") + " --overlay " + tmp.file("j.png") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("j.png")));
  nlohmann::json j;
  std::ifstream(tmp.file("j.json")) >> j;
  EXPECT_EQ(j["format"], "retarget2d.joints/1");
  EXPECT_EQ(j["frames"].size(), 24u);
  EXPECT_EQ(j["frames"][0].size(), j["skeleton"]["nodes"].size());
  EXPECT_GE(j["joints"].size(), 8u);
  size_t faces = 0;
  for (const auto& s : j["segments"]) faces += s["faces"].size();
  EXPECT_EQ(faces, read_sequence(motion).base.n_faces());
  for (const auto& joint : j["joints"]) EXPECT_EQ(joint["segments"].size(), 2u);
}

TEST(CliJoints, BadSequencesAreExitCodeTwoWithNothingWritten) {
  test::TempDir tmp;
  std::filesystem::create_directory(tmp.file("seq"));
  const auto empty = test::run_cli("joints " + tmp.file("seq") + " -o " + tmp.file("j.json"));
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("no frame"), std::string::npos) << empty.err;
  const std::string quad = "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\n";
  std::ofstream(tmp.file("seq/base.obj")) << quad << "f 1 2 3\nf 1 3 4\n";
  std::ofstream(tmp.file("seq/frame_1.obj")) << quad << "f 1 2 3\nf 1 3 4\n";
  std::ofstream(tmp.file("seq/frame_2.obj")) << quad << "f 1 2 4\nf 2 3 4\n";
  const auto faces = test::run_cli("joints " + tmp.file("seq") + " -o " + tmp.file("j.json"));
  EXPECT_EQ(faces.exit_code, 2);
  EXPECT_NE(faces.err.find("frame_2.obj: its face list differs"), std::string::npos) << faces.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("j.json")));
}
