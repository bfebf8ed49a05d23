#include "retarget2d/mesh/face_locator.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace retarget2d {

FaceLocator::FaceLocator(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) : V_(V), F_(F) {
  if (V.rows() == 0 || F.rows() == 0) return;
  const Eigen::Vector2d lo = V.colwise().minCoeff().transpose(), hi = V.colwise().maxCoeff().transpose();
  double edges = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges += (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).norm();
  cell_ = std::max(edges / (3.0 * static_cast<double>(F.rows())), 1e-9 * std::max(1.0, (hi - lo).maxCoeff()));
  origin_ = lo;
  // Bound the grid's size for meshes with a few huge triangles among many small ones.
  const double cells = (hi - lo).x() / cell_ * ((hi - lo).y() / cell_);
  if (cells > 4.0 * static_cast<double>(F.rows())) cell_ *= std::sqrt(cells / (4.0 * static_cast<double>(F.rows())));
  nx_ = static_cast<int>((hi - lo).x() / cell_) + 1;
  ny_ = static_cast<int>((hi - lo).y() / cell_) + 1;
  cells_.assign(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), {});
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::Vector2d a = V.row(F(f, 0)).transpose(), b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(V.row(F(f, k)).transpose());
      b = b.cwiseMax(V.row(F(f, k)).transpose());
    }
    const int x0 = static_cast<int>((a.x() - lo.x()) / cell_), x1 = static_cast<int>((b.x() - lo.x()) / cell_);
    const int y0 = static_cast<int>((a.y() - lo.y()) / cell_), y1 = static_cast<int>((b.y() - lo.y()) / cell_);
    for (int y = y0; y <= std::min(y1, ny_ - 1); ++y)
      for (int x = x0; x <= std::min(x1, nx_ - 1); ++x)
        cells_[static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x)].push_back(
            static_cast<int>(f));
  }
}

FaceLocator::Hit FaceLocator::test(int face, const Eigen::Vector2d& p) const {
  const Eigen::Vector2d a = V_.row(F_(face, 0)).transpose(), b = V_.row(F_(face, 1)).transpose(),
                        c = V_.row(F_(face, 2)).transpose();
  Eigen::Matrix2d T;
  T << b - a, c - a;
  Hit h;
  h.face = face;
  const Eigen::Vector2d uv = T.inverse() * (p - a);
  h.bary = Eigen::Vector3d(1 - uv.x() - uv.y(), uv.x(), uv.y());
  if (h.bary.minCoeff() >= -1e-12) return h;
  // Outside: the nearest point on the triangle's three edges.
  h.distance = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d P[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e = P[(k + 1) % 3] - P[k];
    const double t = std::clamp((p - P[k]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    const double d = (P[k] + t * e - p).norm();
    if (d < h.distance) {
      h.distance = d;
      h.bary.setZero();
      h.bary(k) = 1 - t;
      h.bary((k + 1) % 3) = t;
    }
  }
  return h;
}

FaceLocator::Hit FaceLocator::locate(const Eigen::Vector2d& p) const {
  Hit best;
  best.distance = std::numeric_limits<double>::infinity();
  if (cells_.empty()) return best;
  const int cx = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  // Rings of cells around p's (clamped) cell; a ring can only hold a nearer triangle while its inner
  // edge is closer than the best distance found.
  const double outside = std::max({origin_.x() - p.x(), p.x() - (origin_.x() + nx_ * cell_), origin_.y() - p.y(),
                                   p.y() - (origin_.y() + ny_ * cell_), 0.0});
  for (int ring = 0; ring < std::max(nx_, ny_); ++ring) {
    // Every cell of this ring lies at least this far from p (outside the grid: at least `outside`).
    if (best.face >= 0 && std::max(outside, (ring - 1) * cell_) > best.distance) break;
    for (int y = cy - ring; y <= cy + ring; ++y)
      for (int x = cx - ring; x <= cx + ring; ++x) {
        if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring || x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
        for (const int f : cells_[static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x)]) {
          const Hit h = test(f, p);
          if (h.distance < best.distance) best = h;
          if (best.distance == 0) return best;
        }
      }
  }
  return best;
}

Eigen::Vector2d FaceLocator::carried(const Hit& hit, const Eigen::MatrixX2d& V) const {
  return hit.bary(0) * V.row(F_(hit.face, 0)).transpose() + hit.bary(1) * V.row(F_(hit.face, 1)).transpose() +
         hit.bary(2) * V.row(F_(hit.face, 2)).transpose();
}

} // namespace retarget2d
