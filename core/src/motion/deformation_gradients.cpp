#include "retarget2d/motion/deformation_gradients.h"

namespace retarget2d {
namespace {

// Columns of the edge matrices [v2 - v1, v3 - v1] of every face: e1x, e1y, e2x, e2y.
Eigen::MatrixX4d edge_matrices(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& V) {
  Eigen::MatrixX4d E(F.rows(), 4);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::RowVector2d a = V.row(F(f, 0));
    E.row(f) << V(F(f, 1), 0) - a.x(), V(F(f, 1), 1) - a.y(), V(F(f, 2), 0) - a.x(), V(F(f, 2), 1) - a.y();
  }
  return E;
}

} // namespace

Eigen::MatrixX4d edge_matrix_inverses(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F) {
  const Eigen::MatrixX4d E = edge_matrices(F, V0);
  // O = [e1x e2x; e1y e2y], O^-1 = [e2y -e2x; -e1y e1x] / det.
  const Eigen::ArrayXd det = E.col(0).array() * E.col(3).array() - E.col(2).array() * E.col(1).array();
  const Eigen::ArrayXd inv = (det.abs() > 0).select(1.0 / det, 0.0);
  Eigen::MatrixX4d I(F.rows(), 4);
  I.col(0) = E.col(3).array() * inv;
  I.col(1) = -E.col(2).array() * inv;
  I.col(2) = -E.col(1).array() * inv;
  I.col(3) = E.col(0).array() * inv;
  return I;
}

Eigen::MatrixX4d deformation_gradients(const Eigen::MatrixX4d& inverses, const Eigen::MatrixX3i& F,
                                       const Eigen::MatrixX2d& V) {
  const Eigen::MatrixX4d E = edge_matrices(F, V);
  // O' = [e1x e2x; e1y e2y]; (O' O^-1)_rc = sum_k O'_rk (O^-1)_kc.
  Eigen::MatrixX4d G(F.rows(), 4);
  const auto a = inverses.col(0).array(), b = inverses.col(1).array(), c = inverses.col(2).array(),
             d = inverses.col(3).array();
  G.col(0) = E.col(0).array() * a + E.col(2).array() * c;
  G.col(1) = E.col(0).array() * b + E.col(2).array() * d;
  G.col(2) = E.col(1).array() * a + E.col(3).array() * c;
  G.col(3) = E.col(1).array() * b + E.col(3).array() * d;
  return G;
}

} // namespace retarget2d
