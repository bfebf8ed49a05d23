#include "retarget2d/render/match_overlay.h"

#include "retarget2d/render/skeleton_overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>

namespace retarget2d {

cv::Mat match_overlay(const cv::Mat& reference_picture, const Skeleton& reference, const cv::Mat& target_picture,
                      const Skeleton& target, const SkeletonMatch& match, int side) {
  const cv::Mat a = skeleton_overlay(reference_picture, reference, side),
                b = skeleton_overlay(target_picture, target, side);
  const double sa = static_cast<double>(side) / std::max(reference_picture.cols, reference_picture.rows);
  const double sb = static_cast<double>(side) / std::max(target_picture.cols, target_picture.rows);
  const int gap = side / 10;
  cv::Mat pic(std::max(a.rows, b.rows), a.cols + gap + b.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  a.copyTo(pic(cv::Rect(0, 0, a.cols, a.rows)));
  b.copyTo(pic(cv::Rect(a.cols + gap, 0, b.cols, b.rows)));
  const cv::Point2d shift(a.cols + gap, 0);
  auto frame = [&](const BodyPlan& p, double scale, const cv::Point2d& at) {
    if (p.trunk.empty()) return; // the paper's matcher has no body frame
    const cv::Point2d h = cv::Point2d(p.hind.x(), p.hind.y()) * scale + at,
                      f = cv::Point2d(p.front.x(), p.front.y()) * scale + at;
    cv::line(pic, h, f, cv::Scalar(200, 0, 200), 3, cv::LINE_AA);
    const cv::Point2d m = (h + f) * 0.5;
    cv::arrowedLine(pic, m, m + cv::Point2d(p.down.x(), p.down.y()) * (side / 8.0), cv::Scalar(200, 0, 200), 2,
                    cv::LINE_AA);
    cv::putText(pic, "front", f + cv::Point2d(6, -6), cv::FONT_HERSHEY_SIMPLEX, side / 1400.0, cv::Scalar(200, 0, 200),
                2, cv::LINE_AA);
  };
  frame(match.reference_plan, sa, {0, 0});
  frame(match.target_plan, sb, shift);
  std::map<int, const Skeleton::Node*> ra, tb;
  for (const auto& n : reference.nodes) ra[n.id] = &n;
  for (const auto& n : target.nodes) tb[n.id] = &n;
  for (const auto& p : match.pairs) {
    const auto* x = ra[p.reference];
    const auto* y = tb[p.target];
    if (!x || !y) continue;
    const double c = std::clamp(p.confidence, 0.0, 1.0);
    cv::line(pic, cv::Point2d(x->x, x->y) * sa, cv::Point2d(y->x, y->y) * sb + shift,
             cv::Scalar(40, 200 * c + 30, 220 * (1 - c) + 30), 1, cv::LINE_AA);
  }
  return pic;
}

} // namespace retarget2d
