#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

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

// The measure the matching is judged by, `../shared/tools/match_accuracy.py --program`, run on the built
// program: it must read what the project's own table (tests/bench/match_table) reads.
TEST(CliMatch, TheSharedAccuracyToolScoresThePublicPairsAsTheTableDoes) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const std::string tool = data + "/../tools/match_accuracy.py";
  if (!std::filesystem::exists(tool)) GTEST_SKIP() << tool << " is absent";
  // Debian's Python, where scripts/setup installs numpy and OpenCV for it.
  if (std::system("/usr/bin/python3 -c 'import numpy, cv2' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 lacks numpy or cv2 (python3-numpy, python3-opencv)";
  test::TempDir tmp;
  const std::string cmd = "cd '" + tmp.path() + "' && /usr/bin/python3 '" + tool + "' --data '" + data +
                          "' --program '" + test::cli_path() + "' >out.txt 2>err.txt";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "the tool failed; see " << tmp.file("err.txt");
  std::ifstream f(tmp.file("out.txt"));
  std::string line, last;
  while (std::getline(f, line))
    if (line.find("landmarks right on") != std::string::npos) last = line;
  int right = 0, total = 0;
  ASSERT_EQ(std::sscanf(last.c_str(), "%d/%d", &right, &total), 2) << last;
  std::cout << last << "\n";
  // Measured 105/111 (0.946), as the table's default column; the issue's goal is 90 %.
  EXPECT_EQ(total, 111);
  EXPECT_GE(right, 100);
}
