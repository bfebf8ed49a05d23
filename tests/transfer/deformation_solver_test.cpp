#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/motion/deformation_gradients.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/transfer/deformation_solver.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

// The drawn horse's mesh, about 2000 triangles.
void horse(Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  MeshOptions o;
  o.triangles = 2000;
  mesh_to_matrices(mesh_from_image(Image{draw_character(animal_anatomy("horse"), 800).image, true}, "horse", o).mesh, V,
                   F);
}

} // namespace

TEST(DeformationSolver, TheGradientsOfAMeshGiveTheMeshBack) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  horse(V0, F);
  // Any affine image of the rest pose: its gradients and one pinned vertex reproduce it exactly.
  Eigen::Matrix2d A;
  A << 0.9, -0.3, 0.4, 1.1;
  const Eigen::MatrixX2d V = (V0 * A.transpose()).rowwise() + Eigen::RowVector2d(12, -5);
  const Eigen::MatrixX4d G = deformation_gradients(edge_matrix_inverses(V0, F), F, V);
  const Eigen::VectorXi pinned = Eigen::VectorXi::Constant(1, 7);
  const Eigen::MatrixX2d X = deformation_transfer(V0, F, G, pinned, V.row(7), 1e-3);
  EXPECT_LT((X - V).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(DeformationSolver, TheCachedFactorGivesTheOneOffResultForEveryFrame) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  horse(V0, F);
  const Eigen::VectorXi pinned = (Eigen::VectorXi(3) << 0, 50, 100).finished();
  DeformationSolver solver;
  deformation_precompute(V0, F, pinned, 1e-3, solver);
  for (int frame = 0; frame < 4; ++frame) {
    // Per-face rotations that vary over the mesh: no exact solution, a least-squares compromise.
    Eigen::MatrixX4d G(F.rows(), 4);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      const double angle = 0.3 * std::sin(frame + V0(F(f, 0), 0) / 100);
      G.row(f) << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    }
    Eigen::MatrixX2d P(3, 2);
    for (int c = 0; c < 3; ++c) P.row(c) = V0.row(pinned(c)) + Eigen::RowVector2d(frame, -frame);
    const Eigen::MatrixX2d cached = deformation_solve(solver, G, P);
    const Eigen::MatrixX2d once = deformation_transfer(V0, F, G, pinned, P, 1e-3);
    EXPECT_LT((cached - once).cwiseAbs().maxCoeff(), 1e-8) << "frame " << frame;
    // And the result is a minimum: moving a vertex raises the energy (area-weighted, with the constraints).
    const Eigen::VectorXd area = signed_areas(V0, F).cwiseAbs();
    auto energy = [&](const Eigen::MatrixX2d& X) {
      const Eigen::MatrixX4d D = deformation_gradients(edge_matrix_inverses(V0, F), F, X);
      double e = (area.asDiagonal() * (D - G).rowwise().squaredNorm()).sum();
      for (int c = 0; c < 3; ++c) e += 1e-3 * area.sum() * (X.row(pinned(c)) - P.row(c)).squaredNorm();
      return e;
    };
    Eigen::MatrixX2d nudged = cached;
    nudged(400, 0) += 0.5;
    EXPECT_GT(energy(nudged), energy(cached) * (1 - 1e-12));
  }
}

TEST(DeformationSolver, NoConstraintIsRefused) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  horse(V0, F);
  DeformationSolver s;
  EXPECT_THROW(deformation_precompute(V0, F, Eigen::VectorXi(), 1e-3, s), std::invalid_argument);
}
