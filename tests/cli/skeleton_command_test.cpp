#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

TEST(CliSkeleton, WritesTheSkeletonAndItsOverlay) {
  test::TempDir tmp;
  const std::string horse = std::string(RETARGET2D_SOURCE_DIR) + "/data/characters/horse/image.png";
  const auto r = test::run_cli("skeleton '" + horse + "' -o " + tmp.file("s.json") + " --overlay " + tmp.file("s.png") +
                               " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_GE(summary["E"].get<int>(), 7); // four hooves, nose, tail, ear
  EXPECT_TRUE(std::filesystem::exists(tmp.file("s.png")));
  nlohmann::json s;
  std::ifstream(tmp.file("s.json")) >> s;
  EXPECT_EQ(s["format"], "retarget2d.skeleton/1");
  // The skeleton file given back as input, with its character, checks and passes.
  const auto again =
      test::run_cli("skeleton " + tmp.file("s.json") + " --image '" + horse + "' -o " + tmp.file("t.json"));
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

// A real drawing whose PNG carries an sRGB profile libpng warns about: nothing on stderr.
TEST(CliSkeleton, ReadsARealDrawingQuietly) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  test::TempDir tmp;
  const auto r = test::run_cli("skeleton '" + data + "/characters/glid/deer/image.png' -o " + tmp.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(CliSkeleton, BadInputIsExitCodeTwoWithNothingWritten) {
  test::TempDir tmp;
  std::ofstream(tmp.file("bad.json")) << R"({"format": "retarget2d.skeleton/1", "nodes": [{"id": 0, "x": 1, "y": 1},
      {"id": 1, "x": 9, "y": 9}], "bones": []})";
  const auto r = test::run_cli("skeleton " + tmp.file("bad.json") + " -o " + tmp.file("out.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: not connected"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out.json")));
  const auto missing = test::run_cli("skeleton " + tmp.file("none.png") + " -o " + tmp.file("out.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out.json")));
}
