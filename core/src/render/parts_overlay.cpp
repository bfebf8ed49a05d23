#include "retarget2d/render/parts_overlay.h"

#include "retarget2d/render/skeleton_overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {

cv::Mat parts_picture(const Mesh& mesh, const Eigen::VectorXi& parts, const std::vector<PartBorder>& borders,
                      double scale, cv::Size size) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  mesh_to_matrices(mesh, V, F);
  // White where nothing is drawn, so anti-aliased edges blend towards white, as on a white page.
  cv::Mat pic(size, CV_8UC4, cv::Scalar(255, 255, 255, 0));
  constexpr int kShift = 4;
  auto at = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * scale * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * scale * (1 << kShift))));
  };
  // Light, well-separated hues: the golden angle around the hue circle.
  auto colour = [](int part) {
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(std::fmod(part * 137.508, 360.0) / 2, 110, 235)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    return cv::Scalar(c[0], c[1], c[2], 255);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    cv::Point tri[3];
    for (int k = 0; k < 3; ++k) tri[k] = at(V.row(F(f, k)).transpose());
    cv::fillConvexPoly(pic, tri, 3, colour(parts(f)), cv::LINE_AA, kShift);
  }
  // Seams in grey, then joints in orange over them.
  const int line = std::max(2, std::max(size.width, size.height) / 300);
  for (const bool joints : {false, true})
    for (const auto& r : borders)
      if (r.joint == joints)
        for (Eigen::Index e = 0; e < r.segments.rows(); ++e)
          cv::line(pic, at(r.segments.block<1, 2>(e, 0).transpose()), at(r.segments.block<1, 2>(e, 2).transpose()),
                   joints ? cv::Scalar(0, 140, 255, 255) : cv::Scalar(150, 150, 150, 255), joints ? line : 1,
                   cv::LINE_AA, kShift);
  return pic;
}

cv::Mat parts_overlay(const Mesh& mesh, const Eigen::VectorXi& parts, const std::vector<PartBorder>& borders,
                      const Skeleton& skeleton, int max_side) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  mesh_to_matrices(mesh, V, F);
  const double w = V.col(0).maxCoeff() + 2, h = V.col(1).maxCoeff() + 2;
  const double scale = max_side / std::max(w, h);
  cv::Mat pic;
  cv::cvtColor(parts_picture(mesh, parts, borders, scale,
                             {static_cast<int>(w * scale) + 1, static_cast<int>(h * scale) + 1}),
               pic, cv::COLOR_BGRA2BGR);
  draw_skeleton(pic, skeleton, scale);
  return pic;
}

} // namespace retarget2d
