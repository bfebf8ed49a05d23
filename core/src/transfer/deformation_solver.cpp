#include "retarget2d/transfer/deformation_solver.h"

#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/motion/deformation_gradients.h"

#include <Eigen/CholmodSupport>

#include <stdexcept>
#include <vector>

namespace retarget2d {

struct DeformationSolver::Factor {
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>> cholmod;
};

void deformation_precompute(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& constrained,
                            double weight, DeformationSolver& s) {
  deformation_precompute(V0, F, constrained, Eigen::VectorXd::Constant(constrained.size(), weight), s);
}

void deformation_precompute(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& constrained,
                            const Eigen::VectorXd& weights, DeformationSolver& s) {
  if (constrained.size() == 0) throw std::invalid_argument("deformation_precompute: no constrained vertex");
  if (weights.size() != constrained.size())
    throw std::invalid_argument("deformation_precompute: one weight per vertex");
  const Eigen::Index nv = V0.rows(), nf = F.rows();
  const Eigen::VectorXd area = signed_areas(V0, F).cwiseAbs();
  const Eigen::MatrixX4d inv = edge_matrix_inverses(V0, F);
  // Row 2f + k of the operator gives column k of D_f's coordinate row: for O^-1 = [a b; c d],
  //   column 0: -(a + c) q1 + a q2 + c q3,   column 1: -(b + d) q1 + b q2 + d q3,
  // each scaled by sqrt(area) so A^T A is the area-weighted normal matrix.
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(6 * nf));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double w = std::sqrt(area(f)), a = inv(f, 0), b = inv(f, 1), c = inv(f, 2), d = inv(f, 3);
    if (a == 0 && b == 0 && c == 0 && d == 0) throw std::invalid_argument("deformation_precompute: a zero-area face");
    const int i = F(f, 0), j = F(f, 1), k = F(f, 2);
    const auto r0 = static_cast<int>(2 * f), r1 = r0 + 1;
    t.emplace_back(i, r0, -w * (a + c)), t.emplace_back(j, r0, w * a), t.emplace_back(k, r0, w * c);
    t.emplace_back(i, r1, -w * (b + d)), t.emplace_back(j, r1, w * b), t.emplace_back(k, r1, w * d);
  }
  s.root_area = area.cwiseSqrt();
  s.At.resize(nv, 2 * nf);
  s.At.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> K = s.At * s.At.transpose();
  s.weight = weights * area.sum();
  for (Eigen::Index c = 0; c < constrained.size(); ++c) K.coeffRef(constrained(c), constrained(c)) += s.weight(c);
  K.makeCompressed();
  s.factor = std::make_shared<DeformationSolver::Factor>();
  // Simplicial: a 2D mesh's factor is too sparse for supernodes to pay (measured: 9 against 26 ms a frame
  // at 100k triangles).
  s.factor->cholmod.setMode(Eigen::CholmodSimplicialLLt);
  s.factor->cholmod.compute(K);
  if (s.factor->cholmod.info() != Eigen::Success)
    throw std::invalid_argument("deformation_precompute: the system could not be factorised");
  s.constrained = constrained;
  s.vertices = nv, s.faces = nf;
}

Eigen::MatrixX2d deformation_solve(const DeformationSolver& s, const Eigen::MatrixX4d& G, const Eigen::MatrixX2d& P) {
  // Right-hand side A^T sqrt(W) g for both coordinates at once, straight from the operator's columns:
  // operator row 2f + k gives column k of D_f, whose targets are G_f(0, k) for x and G_f(1, k) for y.
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(s.vertices, 2);
  for (Eigen::Index f = 0; f < s.faces; ++f)
    for (int k = 0; k < 2; ++k) {
      const double w = s.root_area(f), gx = w * G(f, k), gy = w * G(f, 2 + k);
      for (Eigen::SparseMatrix<double>::InnerIterator it(s.At, 2 * f + k); it; ++it) {
        rhs(it.row(), 0) += it.value() * gx;
        rhs(it.row(), 1) += it.value() * gy;
      }
    }
  for (Eigen::Index c = 0; c < s.constrained.size(); ++c) rhs.row(s.constrained(c)) += s.weight(c) * P.row(c);
  return s.factor->cholmod.solve(rhs);
}

Eigen::MatrixX2d deformation_transfer(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::MatrixX4d& G,
                                      const Eigen::VectorXi& constrained, const Eigen::MatrixX2d& P, double weight) {
  DeformationSolver s;
  deformation_precompute(V0, F, constrained, weight, s);
  return deformation_solve(s, G, P);
}

} // namespace retarget2d
