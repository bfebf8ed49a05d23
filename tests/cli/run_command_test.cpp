#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;
namespace fs = std::filesystem;

namespace {

const std::string data = std::string(RETARGET2D_SOURCE_DIR) + "/data";

int files_in(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

} // namespace

TEST(CliRun, TheHorsesGallopOntoTheCamelWithEveryExport) {
  test::TempDir tmp;
  const std::string out = tmp.file("camel");
  const auto r = test::run_cli("run --reference '" + data + "/motions/horse-gallop' --target '" + data +
                               "/characters/camel/image.png' -o " + out + " --formats obj,png,mp4,gif --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json report;
  std::ifstream(out + "/report.json") >> report;
  EXPECT_EQ(report["format"], "retarget2d.report/1");
  ASSERT_EQ(report["frames"], 24);
  ASSERT_EQ(report["per_frame"].size(), 24u);
  for (const auto& f : report["per_frame"]) {
    EXPECT_EQ(f["flipped_triangles"], 0) << "frame " << f["frame"];
    EXPECT_GT(f["energy"].get<double>(), 0);
    EXPECT_GE(f["solve_ms"].get<double>(), 0);
  }
  EXPECT_GE(report["match"]["pairs"].get<int>(), 10);
  nlohmann::json match;
  std::ifstream(out + "/match.json") >> match;
  EXPECT_EQ(match["format"], "retarget2d.match/1");
  EXPECT_EQ(files_in(out + "/mesh"), 25); // base.obj and one per frame
  EXPECT_EQ(files_in(out + "/frames"), 24);
  const cv::Mat first = cv::imread(out + "/frames/frame_0001.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(first.type(), CV_8UC4);
  EXPECT_GT(cv::countNonZero(first.reshape(1, static_cast<int>(first.total())).col(3)), 1000); // drawn
  EXPECT_EQ(first.at<cv::Vec4b>(0, 0)[3], 0);                                                  // transparent
  // The videos play back whole.
  EXPECT_EQ(test::video_frame_count(out + "/animation.mp4"), 24);
  EXPECT_EQ(test::gif_frame_count(out + "/animation.gif"), 24);
  // Nothing left beside it.
  for (const auto& e : fs::directory_iterator(tmp.path())) EXPECT_EQ(e.path().filename(), "camel");
}

// A big drawing: its frames' PNGs whole, its video at most 1920 pixels a side (the frames it holds bounded).
TEST(CliRun, ABigDrawingsVideoIsAtMost1920PixelsASide) {
  test::TempDir tmp;
  cv::Mat camel = cv::imread(data + "/characters/camel/image.png", cv::IMREAD_UNCHANGED), big;
  cv::resize(camel, big, {}, 2.5, 2.5, cv::INTER_CUBIC);
  cv::imwrite(tmp.file("big.png"), big);
  const std::string out = tmp.file("big");
  const auto r = test::run_cli("run --reference '" + data + "/motions/horse-walk' --target " + tmp.file("big.png") +
                               " -o " + out + " --formats png,mp4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat frame = cv::imread(out + "/frames/frame_0001.png", cv::IMREAD_UNCHANGED);
  ASSERT_GT(std::max(frame.cols, frame.rows), 1920);
  cv::VideoCapture video(out + "/animation.mp4");
  ASSERT_TRUE(video.isOpened());
  const double w = video.get(cv::CAP_PROP_FRAME_WIDTH), h = video.get(cv::CAP_PROP_FRAME_HEIGHT);
  EXPECT_LE(std::max(w, h), 1920);
  EXPECT_GE(std::max(w, h), 1900);
  EXPECT_NEAR(w / h, static_cast<double>(frame.cols) / frame.rows, 0.01); // shrunk, not cropped
  EXPECT_EQ(test::video_frame_count(out + "/animation.mp4"), 24);
}

TEST(CliRun, AskedFormatsOnlyAndTheOutdirReplacedWhole) {
  test::TempDir tmp;
  const std::string out = tmp.file("run");
  fs::create_directory(out);
  std::ofstream(out + "/stale.txt") << "old";
  const auto r =
      test::run_cli("run --reference '" + data + "/motions/cat-walk' --target '" + data +
                    "/characters/panther/image.png' -o " + out + "/ --formats obj --triangles 800 --carry-gradients 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json report;
  std::ifstream(out + "/report.json") >> report;
  EXPECT_EQ(report["carry_gradients"], 0.0);
  EXPECT_FALSE(fs::exists(out + "/stale.txt"));
  EXPECT_TRUE(fs::exists(out + "/mesh/frame_0024.obj"));
  EXPECT_FALSE(fs::exists(out + "/frames"));
  EXPECT_FALSE(fs::exists(out + "/animation.mp4"));
}

TEST(CliRun, BadInputIsExitCodeTwoWithNoOutdir) {
  test::TempDir tmp, in;
  const std::string ref = "--reference '" + data + "/motions/horse-walk'";
  const std::string camel = " --target '" + data + "/characters/camel/image.png'";
  const auto expect_refused = [&](const std::string& args, const std::string& message) {
    const auto r = test::run_cli("run " + args + " -o " + tmp.file("out"));
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(tmp.file("out")));
    for (const auto& e : fs::directory_iterator(tmp.path())) ADD_FAILURE() << "left behind: " << e.path();
  };
  expect_refused(ref + camel + " --beta two", "--beta two: must be one, alpha or a positive number");
  expect_refused(ref + camel + " --beta -1", "--beta -1");
  expect_refused(ref + camel + " --formats obj,avi", "unknown format 'avi'");
  expect_refused(ref + camel + " --carry-gradients 2", "--carry-gradients");
  std::ofstream(in.file("pairs.json")) << R"({"pairs": [{"reference": 9999, "target": 0}]})";
  expect_refused(ref + camel + " --pairs " + in.file("pairs.json"),
                 "pairs.json: pairs: the reference has no node 9999");
  // A target that cannot be matched: a plain disc has no limbs.
  cv::Mat disc(400, 400, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::circle(disc, {200, 200}, 150, cv::Scalar(40, 40, 40, 255), cv::FILLED);
  cv::imwrite(in.file("disc.png"), disc);
  expect_refused(ref + " --target " + in.file("disc.png"), "disc.png");
  // Wildly different sizes: the camel drawn 25 pixels wide.
  cv::Mat camel_image = cv::imread(data + "/characters/camel/image.png", cv::IMREAD_UNCHANGED), tiny;
  cv::resize(camel_image, tiny, {}, 0.04, 0.04, cv::INTER_AREA);
  cv::imwrite(in.file("tiny.png"), tiny);
  expect_refused(ref + " --target " + in.file("tiny.png"), "tiny.png");
  // An OUTDIR whose folder does not exist.
  const auto r = test::run_cli("run " + ref + camel + " -o " + tmp.file("no/such/out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("its folder does not exist"), std::string::npos) << r.err;
}
