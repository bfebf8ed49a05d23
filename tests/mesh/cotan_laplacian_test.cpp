#include "retarget2d/mesh/cotan_laplacian.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

using namespace retarget2d;

TEST(CotanLaplacian, RowsSumToZeroAndLinearFunctionsAreHarmonicInside) {
  // A 5 by 5 grid of points, jittered (the inner columns), split into triangles.
  const int n = 5;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(n, V, F);
  for (int y = 0; y < n; ++y)
    for (int x = 1; x + 1 < n; ++x) V(y * n + x, 0) += 0.1 * ((x * 7 + y * 3) % 5 - 2) / 2.0;
  const Eigen::SparseMatrix<double> L = cotan_laplacian(V, F);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(V.rows());
  EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd lin = 2 * V.col(0) - 3 * V.col(1);
  const Eigen::VectorXd Llin = L * lin;
  for (int y = 1; y + 1 < n; ++y)
    for (int x = 1; x + 1 < n; ++x) EXPECT_NEAR(Llin(y * n + x), 0, 1e-9);
  EXPECT_NEAR(lumped_mass(V, F).sum(), (n - 1) * (n - 1), 1e-9);
  EXPECT_GT(signed_areas(V, F).minCoeff(), 0);
}
