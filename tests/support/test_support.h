#pragma once
#include <Eigen/Core>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace retarget2d::test {

// The shared real-data folder, or nothing when it is absent (tests then GTEST_SKIP).
std::optional<std::string> shared_data();

// An n by n grid of unit squares' corners, V(y * n + x) = (x, y), each square split in two
// counter-clockwise triangles.
//   V  n^2 by 2;  F  2 (n - 1)^2 by 3
void grid_mesh(int n, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F);

// In a test body: skips the test unless the shared data folder exists, else binds `var` to its path.
#define RETARGET2D_SHARED_DATA_OR_SKIP(var)                                                                            \
  const auto var##_found = ::retarget2d::test::shared_data();                                                          \
  if (!var##_found) GTEST_SKIP() << "the shared data folder (../shared/data) is absent";                               \
  const std::string var = *var##_found

// A fresh temporary folder, removed when the object goes.
class TempDir {
public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
  std::string path_;
};

// A four-legged silhouette (body, neck, head, four legs, tail) drawn filled in `fg` on `bg`, about `width`
// pixels wide: a stand-in character with legs, concavities and thin parts.
cv::Mat quadruped(int width, const cv::Scalar& fg, const cv::Scalar& bg);

// Writes a one-frame GIF of a CV_8U image (0 = colour 0 black, else colour 1 white), with colour
// `transparent` (-1 for none) transparent.
void write_gif(const std::string& path, const cv::Mat& gray, int transparent = -1);

// Frames in an animated GIF (giflib) and in a video (decoded one by one through OpenCV); -1 when unreadable.
int gif_frame_count(const std::string& path);
int video_frame_count(const std::string& path);

// The retarget2d program built beside the tests.
std::string cli_path();

struct RunResult {
  int exit_code;
  std::string out, err;
};
// Runs the command line with `args` (shell-quoted by the caller).
RunResult run_cli(const std::string& args);
// Runs a shell command, its output captured.
RunResult run_program(const std::string& command);

} // namespace retarget2d::test
