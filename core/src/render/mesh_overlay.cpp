#include "retarget2d/render/mesh_overlay.h"

#include "retarget2d/render/checkerboard.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {
cv::Mat mesh_overlay(const cv::Mat& image, const Mesh& mesh, double min_angle, int max_side) {
  const double scale = static_cast<double>(max_side) / std::max(image.cols, image.rows);
  cv::Mat pic;
  cv::resize(on_checkerboard(image), pic, cv::Size(), scale, scale, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  // Fixed-point drawing (4 fractional bits) keeps sub-pixel positions of small triangles.
  constexpr int kShift = 4;
  auto at = [&](Mesh::VertexHandle v) {
    const auto& p = mesh.point(v);
    return cv::Point(static_cast<int>(std::lround(p[0] * scale * (1 << kShift))),
                     static_cast<int>(std::lround(p[1] * scale * (1 << kShift))));
  };
  const double min_rad = min_angle * M_PI / 180.0;
  for (const auto f : mesh.faces()) {
    std::vector<cv::Point> tri;
    for (const auto v : mesh.fv_range(f)) tri.push_back(at(v));
    bool bad = false;
    for (int i = 0; i < 3; ++i) {
      const cv::Point2d u = tri[(i + 1) % 3] - tri[i], w = tri[(i + 2) % 3] - tri[i];
      bad = bad || std::atan2(std::abs(u.cross(w)), u.dot(w)) < min_rad - 1e-6;
    }
    if (bad) cv::fillConvexPoly(pic, tri, cv::Scalar(0, 150, 255), cv::LINE_AA, kShift);
  }
  const int thin = 1, thick = 2;
  for (const auto e : mesh.edges()) {
    const auto h = mesh.halfedge_handle(e, 0);
    const bool boundary = mesh.is_boundary(e);
    cv::line(pic, at(mesh.from_vertex_handle(h)), at(mesh.to_vertex_handle(h)),
             boundary ? cv::Scalar(40, 40, 220) : cv::Scalar(200, 90, 30), boundary ? thick : thin, cv::LINE_AA,
             kShift);
  }
  return pic;
}

} // namespace retarget2d
