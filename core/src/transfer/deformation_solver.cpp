#include "retarget2d/transfer/deformation_solver.h"

#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/motion/deformation_gradients.h"

#include <Eigen/CholmodSupport>

#include <stdexcept>
#include <vector>

namespace retarget2d {

// CHOLMOD's factor and the dense workspaces of its solve, kept from frame to frame: allocating them anew
// (as Eigen's wrapper does) cost a fresh, page-faulting megabyte per solve at 100k triangles.
struct DeformationSolver::Factor {
  cholmod_common common;
  cholmod_factor* L = nullptr;
  cholmod_dense *B = nullptr, *X = nullptr, *Y = nullptr, *E = nullptr;
  Factor() { cholmod_start(&common); }
  ~Factor() {
    for (cholmod_dense** d : {&B, &X, &Y, &E}) cholmod_free_dense(d, &common);
    cholmod_free_factor(&L, &common);
    cholmod_finish(&common);
  }
  Factor(const Factor&) = delete;
  Factor& operator=(const Factor&) = delete;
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
  // Row 2f + k of the operator A gives column k of D_f's coordinate row: for O^-1 = [a b; c d],
  //   column 0: -(a + c) q1 + a q2 + c q3,   column 1: -(b + d) q1 + b q2 + d q3,
  // each scaled by sqrt(area) so A^T A is the area-weighted normal matrix.
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(6 * nf));
  s.F = F;
  s.coefficients.resize(nf, 6);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const double w = std::sqrt(area(f)), a = inv(f, 0), b = inv(f, 1), c = inv(f, 2), d = inv(f, 3);
    if (a == 0 && b == 0 && c == 0 && d == 0) throw std::invalid_argument("deformation_precompute: a zero-area face");
    const double row[6] = {-(a + c), a, c, -(b + d), b, d};
    for (int i = 0; i < 6; ++i) {
      t.emplace_back(static_cast<int>(2 * f + i / 3), F(f, i % 3), w * row[i]);
      s.coefficients(f, i) = area(f) * row[i]; // the right-hand side's A^T sqrt(W) sqrt(W) g
    }
  }
  Eigen::SparseMatrix<double> A(2 * nf, nv);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseMatrix<double> K = A.transpose() * A;
  s.weight = weights * area.sum();
  for (Eigen::Index c = 0; c < constrained.size(); ++c) K.coeffRef(constrained(c), constrained(c)) += s.weight(c);
  K.makeCompressed();
  auto factor = std::make_shared<DeformationSolver::Factor>();
  cholmod_common& cc = factor->common;
  // Simplicial: a 2D mesh's factor is too sparse for supernodes to pay (measured: 3.2 against 11 ms a solve
  // at 100k triangles).
  cc.supernodal = CHOLMOD_SIMPLICIAL;
  cc.final_ll = 1;
  const Eigen::SparseMatrix<double>& Kc = K;
  cholmod_sparse Kv = Eigen::viewAsCholmod(Kc.selfadjointView<Eigen::Lower>());
  factor->L = cholmod_analyze(&Kv, &cc);
  if (!factor->L || !cholmod_factorize(&Kv, factor->L, &cc) || cc.status != CHOLMOD_OK ||
      factor->L->minor < factor->L->n)
    throw std::invalid_argument("deformation_precompute: the system could not be factorised");
  factor->B = cholmod_zeros(static_cast<size_t>(nv), 2, CHOLMOD_REAL, &cc);
  s.factor = factor;
  s.constrained = constrained;
  s.vertices = nv, s.faces = nf;
}

Eigen::MatrixX2d deformation_solve(const DeformationSolver& s, const Eigen::MatrixX4d& G, const Eigen::MatrixX2d& P) {
  DeformationSolver::Factor& factor = *s.factor;
  // Right-hand side A^T sqrt(W) g for both coordinates at once: operator row 2f + k gives column k of D_f,
  // whose targets are G_f(0, k) for x and G_f(1, k) for y (coefficients hold both sqrt(area) factors).
  Eigen::Map<Eigen::MatrixX2d> rhs(static_cast<double*>(factor.B->x), s.vertices, 2);
  rhs.setZero();
  for (Eigen::Index f = 0; f < s.faces; ++f)
    for (int k = 0; k < 3; ++k) {
      const double c0 = s.coefficients(f, k), c1 = s.coefficients(f, 3 + k);
      rhs(s.F(f, k), 0) += c0 * G(f, 0) + c1 * G(f, 1);
      rhs(s.F(f, k), 1) += c0 * G(f, 2) + c1 * G(f, 3);
    }
  for (Eigen::Index c = 0; c < s.constrained.size(); ++c) rhs.row(s.constrained(c)) += s.weight(c) * P.row(c);
  if (!cholmod_solve2(CHOLMOD_A, factor.L, factor.B, nullptr, &factor.X, nullptr, &factor.Y, &factor.E, &factor.common))
    throw std::runtime_error("deformation_solve: CHOLMOD's solve failed");
  return Eigen::Map<const Eigen::MatrixX2d>(static_cast<const double*>(factor.X->x), s.vertices, 2);
}

Eigen::MatrixX2d deformation_transfer(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::MatrixX4d& G,
                                      const Eigen::VectorXi& constrained, const Eigen::MatrixX2d& P, double weight) {
  DeformationSolver s;
  deformation_precompute(V0, F, constrained, weight, s);
  return deformation_solve(s, G, P);
}

} // namespace retarget2d
