#include "retarget2d/mesh/cotan_laplacian.h"

#include <vector>

namespace retarget2d {

Eigen::VectorXd signed_areas(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  Eigen::VectorXd A(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::RowVector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    A(f) = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
  }
  return A;
}

Eigen::SparseMatrix<double> cotan_laplacian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(F.rows() * 12);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      // The corner at k faces the edge (i, j): cot = (u . v) / |u x v|.
      const int c = F(f, k), i = F(f, (k + 1) % 3), j = F(f, (k + 2) % 3);
      const Eigen::RowVector2d u = V.row(i) - V.row(c), v = V.row(j) - V.row(c);
      const double cross = std::abs(u.x() * v.y() - u.y() * v.x());
      if (cross <= 0) continue; // a degenerate triangle adds nothing rather than infinity
      const double w = 0.5 * u.dot(v) / cross;
      t.emplace_back(i, j, w), t.emplace_back(j, i, w), t.emplace_back(i, i, -w), t.emplace_back(j, j, -w);
    }
  Eigen::SparseMatrix<double> L(V.rows(), V.rows());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd lumped_mass(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  const Eigen::VectorXd A = signed_areas(V, F).cwiseAbs();
  Eigen::VectorXd M = Eigen::VectorXd::Zero(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) M(F(f, k)) += A(f) / 3;
  return M;
}

} // namespace retarget2d
