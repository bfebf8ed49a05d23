#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

TEST(CliMatch, MatchesAReferenceMotionToATargetDrawing) {
  test::TempDir tmp;
  const std::string data = std::string(RETARGET2D_SOURCE_DIR) + "/data";
  const auto r = test::run_cli("match '" + data + "/motions/horse-walk' '" + data + "/characters/camel/image.png' -o " +
                               tmp.file("m.json") + " --overlay " + tmp.file("m.png") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("m.png")));
  nlohmann::json m;
  std::ifstream(tmp.file("m.json")) >> m;
  EXPECT_EQ(m["format"], "retarget2d.match/1");
  EXPECT_EQ(m["matcher"], "default");
  EXPECT_GE(m["pairs"].size(), 10u);
  for (const auto& p : m["pairs"]) {
    EXPECT_TRUE(p.contains("step1") && p.contains("step2") && p.contains("score") && p.contains("confidence"));
  }
}

TEST(CliMatch, ThePapersMatcherOnRequest) {
  test::TempDir tmp;
  const std::string data = std::string(RETARGET2D_SOURCE_DIR) + "/data/characters";
  const auto r =
      test::run_cli("match '" + data + "/panther/image.png' '" + data + "/cat/image.png' --matcher paper -o " +
                    tmp.file("m.json") + " --overlay " + tmp.file("m.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json m;
  std::ifstream(tmp.file("m.json")) >> m;
  EXPECT_EQ(m["matcher"], "paper");
  EXPECT_FALSE(m["pairs"].empty());
  const auto bad = test::run_cli("match '" + data + "/panther/image.png' '" + data +
                                 "/cat/image.png' --matcher best -o " + tmp.file("n.json"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("n.json")));
}

TEST(CliMatch, BadInputIsExitCodeTwoWithNothingWritten) {
  test::TempDir tmp;
  const std::string data = std::string(RETARGET2D_SOURCE_DIR) + "/data";
  std::ofstream(tmp.file("pairs.json")) << R"({"pairs": [{"reference": 9999, "target": 0}]})";
  const auto r =
      test::run_cli("match '" + data + "/characters/horse/image.png' '" + data + "/characters/camel/image.png' -o " +
                    tmp.file("m.json") + " --pairs " + tmp.file("pairs.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("pairs.json: pairs: the reference has no node 9999"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("m.json")));
  const auto missing = test::run_cli("match " + tmp.file("none.png") + " '" + data +
                                     "/characters/camel/image.png' -o " + tmp.file("m.json"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("m.json")));
}
