#include "retarget2d/synth/skinning.h"

#include "retarget2d/mesh/cotan_laplacian.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <stdexcept>

namespace retarget2d {

std::vector<int> segment_owners(const Anatomy& a, const Eigen::MatrixX2d& P) {
  const SegmentEnds e = segment_ends(a);
  std::vector<int> owners(P.rows());
  for (Eigen::Index p = 0; p < P.rows(); ++p) {
    const Eigen::Vector2d q = P.row(p).transpose();
    int best = -1, nearest = 0;
    double best_d = INFINITY, nearest_d = INFINITY;
    for (size_t i = 0; i < a.segments.size(); ++i) {
      const auto& s = a.segments[i];
      const Eigen::Vector2d ab = e.end[i] - e.start[i];
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((q - e.start[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (q - e.start[i] - t * ab).norm() - (s.r0 + t * (s.r1 - s.r0)) - kOutlineWidth;
      if (d < nearest_d) nearest_d = d, nearest = static_cast<int>(i);
      if (d > 1e-3) continue; // not covered (a little slack for the anti-aliased edge)
      const bool higher = best < 0 || s.layer > a.segments[best].layer;
      if (higher || (s.layer == a.segments[best].layer && d < best_d)) best = static_cast<int>(i), best_d = d;
    }
    owners[p] = best >= 0 ? best : nearest;
  }
  return owners;
}

Eigen::MatrixXd diffused_weights(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& owners,
                                 int segments, double sigma) {
  const Eigen::VectorXd M = lumped_mass(V, F);
  Eigen::SparseMatrix<double> A = -sigma * sigma * cotan_laplacian(V, F);
  for (Eigen::Index i = 0; i < V.rows(); ++i) A.coeffRef(i, i) += M(i);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success) throw std::runtime_error("diffused_weights: the mesh has no area");
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(V.rows(), segments);
  for (Eigen::Index i = 0; i < V.rows(); ++i) B(i, owners[i]) = M(i);
  return solver.solve(B);
}

std::vector<Affine2> segment_transforms(const Anatomy& rest, const Anatomy& posed) {
  const SegmentEnds r = segment_ends(rest), p = segment_ends(posed);
  std::vector<Affine2> T(rest.segments.size());
  for (size_t i = 0; i < T.size(); ++i) {
    const double turn = (posed.segments[i].angle - rest.segments[i].angle) * M_PI / 180;
    const double t0 = rest.segments[i].angle * M_PI / 180;
    const double k = rest.segments[i].length > 0 ? posed.segments[i].length / rest.segments[i].length : 1;
    const Eigen::Vector2d axis(std::cos(t0), std::sin(t0));
    const Eigen::Matrix2d stretch = k * axis * axis.transpose() + (Eigen::Matrix2d::Identity() - axis * axis.transpose()) / k;
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(turn).toRotationMatrix();
    T[i].leftCols<2>() = R * stretch;
    T[i].col(2) = p.start[i] - R * stretch * r.start[i];
  }
  return T;
}

Eigen::MatrixX2d blend_skinning(const Eigen::MatrixX2d& V, const Eigen::MatrixXd& W, const std::vector<Affine2>& T) {
  Eigen::MatrixX2d out = Eigen::MatrixX2d::Zero(V.rows(), 2);
  Eigen::MatrixX3d Vh(V.rows(), 3);
  Vh << V, Eigen::VectorXd::Ones(V.rows());
  for (size_t j = 0; j < T.size(); ++j) out += W.col(j).asDiagonal() * (Vh * T[j].transpose());
  return out;
}

} // namespace retarget2d
