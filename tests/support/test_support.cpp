#include "support/test_support.h"

#include <gif_lib.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace retarget2d::test {

void grid_mesh(int n, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  V.resize(n * n, 2);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) V.row(y * n + x) << x, y;
  F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int y = 0; y + 1 < n; ++y)
    for (int x = 0; x + 1 < n; ++x) {
      const int a = y * n + x;
      F.row(f++) << a, a + 1, a + n + 1;
      F.row(f++) << a, a + n + 1, a + n;
    }
}

std::optional<std::string> shared_data() {
  const char* env = std::getenv("RETARGET2D_SHARED_DATA");
  const std::string dir = env && *env ? env : RETARGET2D_SHARED_DATA_DEFAULT;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return fs::canonical(dir, ec).string();
  return std::nullopt;
}

TempDir::TempDir() {
  std::random_device rd;
  for (int i = 0; i < 100; ++i) {
    fs::path p = fs::temp_directory_path() / ("retarget2d-test-" + std::to_string(rd()));
    if (fs::create_directory(p)) {
      path_ = p.string();
      return;
    }
  }
  throw std::runtime_error("cannot make a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

cv::Mat quadruped(int width, const cv::Scalar& fg, const cv::Scalar& bg) {
  const double s = width / 100.0;
  cv::Mat img(static_cast<int>(80 * s), width, CV_8UC3, bg);
  auto P = [&](double x, double y) { return cv::Point(static_cast<int>(x * s), static_cast<int>(y * s)); };
  auto limb = [&](cv::Point a, cv::Point b, double thick) {
    cv::line(img, a, b, fg, std::max(1, static_cast<int>(thick * s)), cv::LINE_8);
    cv::circle(img, b, std::max(1, static_cast<int>(thick * s / 2)), fg, cv::FILLED);
  };
  cv::ellipse(img, P(50, 35), cv::Size(static_cast<int>(28 * s), static_cast<int>(12 * s)), 0, 0, 360, fg, cv::FILLED);
  limb(P(72, 30), P(82, 14), 9); // neck
  cv::ellipse(img, P(86, 14), cv::Size(static_cast<int>(9 * s), static_cast<int>(5 * s)), 20, 0, 360, fg,
              cv::FILLED);                                      // head
  limb(P(80, 8), P(78, 3), 3);                                  // ear
  limb(P(28, 40), P(24, 56), 6), limb(P(24, 56), P(27, 72), 4); // hind legs
  limb(P(36, 42), P(38, 57), 6), limb(P(38, 57), P(36, 72), 4);
  limb(P(64, 42), P(63, 57), 6), limb(P(63, 57), P(65, 72), 4); // front legs
  limb(P(72, 40), P(75, 56), 6), limb(P(75, 56), P(73, 72), 4);
  limb(P(23, 30), P(10, 45), 3); // tail
  return img;
}

int gif_frame_count(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) return -1;
  const int n = DGifSlurp(gif) == GIF_OK ? gif->ImageCount : -1;
  DGifCloseFile(gif, &error);
  return n;
}

int video_frame_count(const std::string& path) {
  cv::VideoCapture video(path);
  if (!video.isOpened()) return -1;
  int n = 0;
  cv::Mat frame;
  while (video.read(frame)) ++n;
  return n;
}

void write_gif(const std::string& path, const cv::Mat& gray, int transparent) {
  int error = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &error);
  if (!gif) throw std::runtime_error("cannot write " + path);
  GifColorType colours[2] = {{0, 0, 0}, {255, 255, 255}};
  ColorMapObject* map = GifMakeMapObject(2, colours);
  EGifSetGifVersion(gif, true);
  EGifPutScreenDesc(gif, gray.cols, gray.rows, 1, 0, map);
  if (transparent >= 0) {
    GraphicsControlBlock gcb{};
    gcb.TransparentColor = transparent;
    gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
    GifByteType ext[4];
    const size_t n = EGifGCBToExtension(&gcb, ext);
    EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext);
  }
  EGifPutImageDesc(gif, 0, 0, gray.cols, gray.rows, false, nullptr);
  std::vector<GifPixelType> row(gray.cols);
  for (int r = 0; r < gray.rows; ++r) {
    for (int c = 0; c < gray.cols; ++c) row[c] = gray.at<uchar>(r, c) ? 1 : 0;
    EGifPutLine(gif, row.data(), gray.cols);
  }
  EGifCloseFile(gif, &error);
  GifFreeMapObject(map);
}

std::string cli_path() {
  return RETARGET2D_CLI;
}

RunResult run_cli(const std::string& args) {
  return run_program("'" + cli_path() + "' " + args);
}

RunResult run_program(const std::string& command) {
  TempDir tmp;
  const std::string out = tmp.file("out"), err = tmp.file("err");
  const std::string cmd = command + " >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  };
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

} // namespace retarget2d::test
