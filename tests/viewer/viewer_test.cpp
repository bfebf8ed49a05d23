// The viewer program: under Xvfb it opens its window, draws the retargeted frame and saves the screenshot,
// and scrubbing to another frame moves the target; bad input exits 2 before any window, with nothing written.
// Only one test here starts an X server (xvfb-run -a races when two start at once).
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>

using namespace retarget2d;

namespace {

const std::string kData = RETARGET2D_SOURCE_DIR "/data/";

test::RunResult view(const std::string& args) {
  return test::run_program("xvfb-run -a -s '-screen 0 1280x720x24' '" RETARGET2D_VIEWER "' " + args);
}

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// Pixels of the picture's right part (the target's view) that are not the white background.
cv::Mat drawn(const cv::Mat& shot) {
  cv::Mat gray, mask;
  cv::cvtColor(shot(cv::Rect(815, 0, shot.cols - 815, shot.rows)), gray, cv::COLOR_BGR2GRAY);
  cv::threshold(gray, mask, 245, 255, cv::THRESH_BINARY_INV);
  return mask;
}

} // namespace

TEST(Viewer, DrawsTheRetargetedFrameAndScrubs) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup installs it)";
  test::TempDir tmp;
  const std::string args = "--reference '" + kData + "motions/horse-gallop' --target '" + kData +
                           "characters/camel/image.png' --screenshot ";
  const test::RunResult a = view(args + "'" + tmp.file("a.png") + "' --frame 0");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const test::RunResult b = view(args + "'" + tmp.file("b.png") + "' --frame 12");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const cv::Mat shot_a = cv::imread(tmp.file("a.png")), shot_b = cv::imread(tmp.file("b.png"));
  ASSERT_EQ(shot_a.cols, 1280);
  ASSERT_EQ(shot_a.rows, 720);
  // The camel is drawn, in its own colours (its texture, not the clear colour). Measured: 9 to 10 % of its
  // view drawn, 14k pixels of its tan.
  const cv::Mat ma = drawn(shot_a), mb = drawn(shot_b);
  const double share = cv::countNonZero(ma) / static_cast<double>(ma.total());
  EXPECT_GT(share, 0.05);
  cv::Mat camel_brown;
  cv::inRange(shot_a, cv::Scalar(60, 120, 170), cv::Scalar(150, 200, 240), camel_brown);
  EXPECT_GT(cv::countNonZero(camel_brown), 2000);
  // Frame 12 of the gallop has the camel elsewhere: measured, 93 % of frame 0's drawn pixels differ.
  cv::Mat moved;
  cv::bitwise_xor(ma, mb, moved);
  EXPECT_GT(cv::countNonZero(moved), 0.1 * cv::countNonZero(ma));

  // The reference in its motion parts: its joints' orange borders drawn where its picture was.
  const test::RunResult c = view(args + "'" + tmp.file("c.png") + "' --frame 0 --python 'view.parts = True'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const cv::Mat shot_c = cv::imread(tmp.file("c.png"));
  const cv::Rect left(350, 0, 465, 720);
  cv::Mat orange_a, orange_c;
  cv::inRange(shot_a(left), cv::Scalar(0, 120, 230), cv::Scalar(40, 160, 255), orange_a);
  cv::inRange(shot_c(left), cv::Scalar(0, 120, 230), cv::Scalar(40, 160, 255), orange_c);
  EXPECT_GT(cv::countNonZero(orange_c), cv::countNonZero(orange_a) + 200);
}

// No display at all: the input is read before a window is asked for.
TEST(Viewer, BadInputExits2WithOneLineAndNoScreenshot) {
  test::TempDir tmp;
  const std::string gallop = "--reference '" + kData + "motions/horse-gallop' ";
  const std::string camel = "--target '" + kData + "characters/camel/image.png' ";
  const std::string shot = " --screenshot '" + tmp.file("x.png") + "'";
  const struct {
    std::string args, named; // what is wrong, and what the message must name
  } cases[] = {
      {"--reference /nonexistent/gallop " + camel + shot, "/nonexistent/gallop"},
      {gallop + camel + "--frame 24" + shot, "has 24 frames"},
      {gallop + camel + "--reference-image /nonexistent/horse.png" + shot, "/nonexistent/horse.png"},
      {gallop + camel + "--python 'view.beta = \"wide\"'" + shot, "--python view.beta"},
      {gallop + camel + "--screenshot '" + tmp.file("no/such/x.png") + "'", "its folder does not exist"},
  };
  for (const auto& c : cases) {
    const test::RunResult r =
        test::run_program("env -u DISPLAY -u WAYLAND_DISPLAY '" RETARGET2D_VIEWER "' " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path()));
}
