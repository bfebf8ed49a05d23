#include "retarget2d/render/skeleton_overlay.h"

#include "retarget2d/render/checkerboard.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {

void draw_skeleton(cv::Mat& pic, const Skeleton& skeleton, double scale) {
  const int max_side = std::max(pic.cols, pic.rows);
  constexpr int kShift = 4;
  auto at = [&](double x, double y) {
    return cv::Point(static_cast<int>(std::lround(x * scale * (1 << kShift))),
                     static_cast<int>(std::lround(y * scale * (1 << kShift))));
  };
  const int line = std::max(2, max_side / 400);
  for (const auto& b : skeleton.bones) {
    std::vector<cv::Point> pts;
    for (Eigen::Index i = 0; i < b.path.rows(); ++i) pts.push_back(at(b.path(i, 0), b.path(i, 1)));
    cv::polylines(pic, pts, false, cv::Scalar(40, 160, 40), line, cv::LINE_AA, kShift);
  }
  const int dot = std::max(5, max_side / 150);
  const double font = max_side / 1800.0;
  for (const auto& n : skeleton.nodes) {
    const cv::Scalar colour = n.label == 'A'   ? cv::Scalar(40, 40, 220)
                              : n.label == 'C' ? cv::Scalar(0, 170, 240)
                                               : cv::Scalar(200, 90, 30);
    const cv::Point p = at(n.x, n.y);
    cv::circle(pic, p, dot << kShift, colour, cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(pic, p, dot << kShift, cv::Scalar(255, 255, 255), 1, cv::LINE_AA, kShift);
    const cv::Point text(static_cast<int>(n.x * scale) + dot + 2, static_cast<int>(n.y * scale) - dot - 2);
    cv::putText(pic, std::string(1, n.label), text, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), 4,
                cv::LINE_AA);
    cv::putText(pic, std::string(1, n.label), text, cv::FONT_HERSHEY_SIMPLEX, font, colour, 2, cv::LINE_AA);
  }
}

cv::Mat skeleton_overlay(const cv::Mat& image, const Skeleton& skeleton, int max_side) {
  const double scale = static_cast<double>(max_side) / std::max(image.cols, image.rows);
  cv::Mat pic;
  cv::resize(on_checkerboard(image), pic, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  pic = 0.55 * pic + 0.45 * cv::Scalar(255, 255, 255); // fade the drawing so the skeleton reads
  draw_skeleton(pic, skeleton, scale);
  return pic;
}

} // namespace retarget2d
