#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;
namespace fs = std::filesystem;

namespace {

std::string q(const std::string& s) {
  return "'" + s + "'";
}

int count_lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

} // namespace

TEST(CliMesh, WritesTheMeshAndAJsonSummary) {
  test::TempDir tmp;
  ASSERT_TRUE(cv::imwrite(tmp.file("q.png"), test::quadruped(500, cv::Scalar::all(0), cv::Scalar::all(255))));
  const auto r =
      test::run_cli("mesh " + q(tmp.file("q.png")) + " -o " + q(tmp.file("q.obj")) + " --triangles 800 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp.file("q.obj")));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["triangles"].get<int>(), 800, 120);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["holes"], 0);
  EXPECT_GE(j["smallest_angle"].get<double>(), 0.0);
  EXPECT_NEAR(j["coverage"].get<double>(), 1.0, 0.02);
  EXPECT_EQ(j["foreground"], "colour");
  EXPECT_TRUE(j.contains("below_min_angle"));
}

TEST(CliMesh, HelpExitsZero) {
  const auto r = test::run_cli("mesh --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--triangles"), std::string::npos);
}

TEST(CliMesh, BadInputIsOneLineExitTwoAndNoOutput) {
  test::TempDir tmp;
  ASSERT_TRUE(cv::imwrite(tmp.file("blank.png"), cv::Mat(60, 60, CV_8UC3, cv::Scalar::all(255))));
  std::ofstream(tmp.file("junk.png")) << "junk";
  const std::string out = tmp.file("out.obj");
  for (const std::string& args :
       {"mesh " + q(tmp.file("none.png")) + " -o " + q(out), "mesh " + q(tmp.file("junk.png")) + " -o " + q(out),
        "mesh " + q(tmp.file("blank.png")) + " -o " + q(out), "mesh " + q(tmp.file("blank.png")),
        "mesh " + q(tmp.file("blank.png")) + " -o " + q(out) + " --triangles -5", std::string("frobnicate")}) {
    const auto r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = test::run_cli("mesh " + q(tmp.file("blank.png")) + " -o " + q(out));
  EXPECT_NE(r.err.find("blank.png: no foreground"), std::string::npos) << r.err;
}

TEST(CliMesh, UnwritableOutputIsExitTwo) {
  test::TempDir tmp;
  ASSERT_TRUE(cv::imwrite(tmp.file("q.png"), test::quadruped(300, cv::Scalar::all(0), cv::Scalar::all(255))));
  const auto r = test::run_cli("mesh " + q(tmp.file("q.png")) + " -o " + q(tmp.file("no/such/dir/q.obj")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  // A bad overlay path stops the command before the mesh is written.
  const auto o = test::run_cli("mesh " + q(tmp.file("q.png")) + " -o " + q(tmp.file("q.obj")) + " --overlay " +
                               q(tmp.file("no/dir/o.png")));
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_FALSE(fs::exists(tmp.file("q.obj")));
}

TEST(CliMesh, WarnsWhenTheCharacterTouchesTheBorderButMeshesIt) {
  test::TempDir tmp;
  cv::Mat img = test::quadruped(300, cv::Scalar::all(0), cv::Scalar::all(255));
  img = img(cv::Rect(0, 0, img.cols, img.rows * 85 / 100)).clone(); // feet cut off by the bottom edge
  ASSERT_TRUE(cv::imwrite(tmp.file("cut.png"), img));
  const auto r = test::run_cli("mesh " + q(tmp.file("cut.png")) + " -o " + q(tmp.file("cut.obj")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("touches the image border"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(tmp.file("cut.obj")));
}
