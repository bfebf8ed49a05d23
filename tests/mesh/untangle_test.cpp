#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/untangle.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

int turned(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  return static_cast<int>((signed_areas(V, F).array() <= 0).count());
}

} // namespace

TEST(Untangle, AnUntangledMeshIsLeftAsItIs) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(5, V, F);
  Eigen::MatrixX2d W = V;
  W.col(0) *= 1.3; // stretched, not turned
  const Eigen::MatrixX2d before = W;
  EXPECT_EQ(untangle(W, F, V), 0);
  EXPECT_EQ((W - before).norm(), 0);
}

TEST(Untangle, AVertexDraggedAcrossItsNeighboursIsBroughtBackLocally) {
  const int n = 8;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(n, V, F);
  // An interior vertex pulled past its neighbours, and a vertex of the outline pushed into the mesh (a notch
  // crushed), as a least-squares solve leaves them.
  Eigen::MatrixX2d W = V;
  const int inner = 3 * n + 3, edge = 4;
  W.row(inner) += Eigen::RowVector2d(1.6, 1.3);
  W.row(edge) += Eigen::RowVector2d(0.2, 1.5);
  ASSERT_GT(turned(W, F), 3);
  const Eigen::MatrixX2d before = W;
  EXPECT_EQ(untangle(W, F, V), 0);
  EXPECT_EQ(turned(W, F), 0);
  // Only vertices near the two moved.
  for (int v = 0; v < V.rows(); ++v) {
    const double near = std::min((V.row(v) - V.row(inner)).lpNorm<Eigen::Infinity>(),
                                 (V.row(v) - V.row(edge)).lpNorm<Eigen::Infinity>());
    if (near > 3) {
      EXPECT_EQ((W.row(v) - before.row(v)).norm(), 0) << "vertex " << v;
    }
  }
}

TEST(Untangle, CountsWhatIsLeftTurnedOver) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(6, V, F);
  Eigen::MatrixX2d W = V;
  W.col(0) *= -1; // mirrored: every triangle turned over
  const Eigen::MatrixX2d before = W;
  EXPECT_EQ(untangle(W, F, V, 0), F.rows());
  EXPECT_EQ((W - before).norm(), 0);
  const int left = untangle(W, F, V, 1);
  EXPECT_EQ(left, turned(W, F));
  EXPECT_GT(left, 0);
}

TEST(Untangle, ThePrecomputedSplitGivesWhatTheOneOffGives) {
  const int n = 8;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(n, V, F);
  UntangleData data;
  untangle_precompute(F, V, data);
  for (const int v : {3 * n + 3, 2 * n + 5, 4}) {
    Eigen::MatrixX2d a = V;
    a.row(v) += Eigen::RowVector2d(1.4, 1.2);
    Eigen::MatrixX2d b = a;
    EXPECT_EQ(untangle(a, F, V), untangle_solve(data, b));
    EXPECT_EQ((a - b).norm(), 0) << "vertex " << v;
  }
}
