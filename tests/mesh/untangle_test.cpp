#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/untangle.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

// An n by n grid of unit squares' corners, each square split in two counter-clockwise triangles.
void grid(int n, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  V.resize(n * n, 2);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) V.row(y * n + x) << x, y;
  F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int y = 0; y + 1 < n; ++y)
    for (int x = 0; x + 1 < n; ++x) {
      const int a = y * n + x;
      F.row(f++) << a, a + 1, a + n + 1;
      F.row(f++) << a, a + n + 1, a + n;
    }
}

int turned(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  return static_cast<int>((signed_areas(V, F).array() <= 0).count());
}

} // namespace

TEST(Untangle, AnUntangledMeshIsLeftAsItIs) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  grid(5, V, F);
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
  grid(n, V, F);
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
  grid(6, V, F);
  Eigen::MatrixX2d W = V;
  W.col(0) *= -1; // mirrored: every triangle turned over
  const Eigen::MatrixX2d before = W;
  EXPECT_EQ(untangle(W, F, V, 0), F.rows());
  EXPECT_EQ((W - before).norm(), 0);
  const int left = untangle(W, F, V, 1);
  EXPECT_EQ(left, turned(W, F));
  EXPECT_GT(left, 0);
}
