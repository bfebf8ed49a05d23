#include "retarget2d/mesh/mesh_mask.h"

#include "retarget2d/error.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace retarget2d {

cv::Mat mesh_mask(const Mesh& mesh) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  mesh_to_matrices(mesh, V, F);
  if (V.rows() == 0 || F.rows() == 0) throw InputError("the mesh is empty");
  constexpr double kMaxSide = 16384;
  if (V.minCoeff() < -1 || V.maxCoeff() > kMaxSide || !V.allFinite())
    throw InputError("the mesh is not in image pixel coordinates (0 to 16384)");
  const int w = static_cast<int>(std::ceil(V.col(0).maxCoeff())) + 2, h = static_cast<int>(std::ceil(V.col(1).maxCoeff())) + 2;
  cv::Mat mask(h, w, CV_8U, cv::Scalar(0));
  constexpr int kShift = 4; // sub-pixel vertex positions; pixel centres at +0.5
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    cv::Point tri[3];
    for (int k = 0; k < 3; ++k)
      tri[k] = cv::Point(static_cast<int>(std::lround((V(F(f, k), 0) - 0.5) * (1 << kShift))),
                         static_cast<int>(std::lround((V(F(f, k), 1) - 0.5) * (1 << kShift))));
    cv::fillConvexPoly(mask, tri, 3, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

} // namespace retarget2d
