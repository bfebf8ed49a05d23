#include "retarget2d/mesh/mesh_mask.h"

#include "retarget2d/error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {

namespace {

// The faces of V, F rasterised `fine` times finer than mesh_mask's raster, of `size` (its own size):
// CV_8U, 255 inside a face.
cv::Mat raster(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const cv::Size& size, int fine) {
  cv::Mat mask(size.height * fine, size.width * fine, CV_8U, cv::Scalar(0));
  constexpr int kShift = 4; // sub-pixel vertex positions; pixel centres at +0.5
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    cv::Point tri[3];
    for (int k = 0; k < 3; ++k)
      tri[k] = cv::Point(static_cast<int>(std::lround((V(F(f, k), 0) * fine - 0.5) * (1 << kShift))),
                         static_cast<int>(std::lround((V(F(f, k), 1) * fine - 0.5) * (1 << kShift))));
    cv::fillConvexPoly(mask, tri, 3, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

// The mesh as matrices, checked to be in image pixels, and the raster size that holds it.
cv::Size pixels(const Mesh& mesh, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  mesh_to_matrices(mesh, V, F);
  if (V.rows() == 0 || F.rows() == 0) throw InputError("the mesh is empty");
  constexpr double kMaxSide = 16384;
  if (V.minCoeff() < -1 || V.maxCoeff() > kMaxSide || !V.allFinite())
    throw InputError("the mesh is not in image pixel coordinates (0 to 16384)");
  return {static_cast<int>(std::ceil(V.col(0).maxCoeff())) + 2, static_cast<int>(std::ceil(V.col(1).maxCoeff())) + 2};
}

} // namespace

cv::Mat mesh_mask(const Mesh& mesh) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  const cv::Size size = pixels(mesh, V, F);
  return raster(V, F, size, 1);
}

cv::Mat mesh_coverage(const Mesh& mesh) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  const cv::Size size = pixels(mesh, V, F);
  const int fine = std::clamp(4096 / std::max(size.width, size.height), 1, 4);
  if (fine == 1) return raster(V, F, size, 1);
  cv::Mat coverage;
  cv::resize(raster(V, F, size, fine), coverage, size, 0, 0, cv::INTER_AREA);
  return coverage;
}

cv::Mat close_slits(const cv::Mat& mask, int width) {
  const int k = 2 * (width / 2) + 1;
  cv::Mat padded, closed;
  cv::copyMakeBorder(mask > 0, padded, k, k, k, k, cv::BORDER_CONSTANT, 0);
  cv::morphologyEx(padded, closed, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
  // Background components of each: the one touching the border is outside, the others are holes.
  auto holes = [](const cv::Mat& m) {
    cv::Mat labels;
    cv::connectedComponents(m == 0, labels, 4, CV_32S);
    return labels;
  };
  const cv::Mat before = holes(padded), after = holes(closed);
  const int outside_before = before.at<int>(0, 0), outside_after = after.at<int>(0, 0);
  // A hole of `closed` whose pixels were outside before is new: reopen the closing pixels around it.
  cv::Mat added = closed & (padded == 0), reopen = cv::Mat::zeros(closed.size(), CV_8U);
  double top = 0;
  cv::minMaxLoc(after, nullptr, &top);
  for (int label = 1; label <= static_cast<int>(top); ++label) {
    if (label == outside_after) continue;
    const cv::Mat hole = after == label;
    if (cv::countNonZero(hole & (before == outside_before)) == 0) continue; // a hole before too
    cv::Mat grown;
    cv::dilate(hole, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * k + 1, 2 * k + 1}));
    reopen |= grown & added;
  }
  closed.setTo(0, reopen);
  return closed(cv::Rect(k, k, mask.cols, mask.rows)).clone();
}

} // namespace retarget2d
