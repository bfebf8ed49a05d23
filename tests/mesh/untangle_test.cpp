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

TEST(Untangle, ATangleAtTheOutlineThatNoVertexAloneUndoesIsLaidOutAnew) {
  const int n = 18;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  test::grid_mesh(n, V, F);
  // Thirty vertices by the outline (rows 0 to 4, columns 6 to 11) thrown up to two spacings: 22 triangles
  // turned over, 2 of them where stepping any one vertex turns another over (the sweeps alone leave them).
  const double d[5][6][2] = {
      {{-0.405, -1.620}, {1.866, -0.560}, {-0.946, -1.138}, {-0.085, 1.043}, {0.367, -0.609}, {-1.694, -1.738}},
      {{-0.191, 0.021}, {0.337, 1.810}, {1.812, 1.523}, {0.170, -1.840}, {-1.693, 1.187}, {-1.315, 0.757}},
      {{-1.405, -0.715}, {-1.225, 0.147}, {0.234, -0.459}, {1.199, 1.829}, {-0.079, 1.065}, {-0.731, 0.975}},
      {{1.927, 1.185}, {0.019, 0.295}, {-1.424, 0.324}, {0.556, 0.385}, {-1.655, -1.107}, {0.194, -1.843}},
      {{-1.584, -1.636}, {-1.683, -1.277}, {1.551, -0.997}, {1.480, -1.854}, {0.287, -1.745}, {0.293, -1.479}}};
  Eigen::MatrixX2d W = V;
  for (int y = 0; y <= 4; ++y)
    for (int x = 6; x <= 11; ++x) W.row(y * n + x) += Eigen::RowVector2d(d[y][x - 6][0], d[y][x - 6][1]);
  ASSERT_EQ(turned(W, F), 22);
  const Eigen::MatrixX2d before = W;
  EXPECT_EQ(untangle(W, F, V), 0);
  EXPECT_EQ(turned(W, F), 0);
  for (int v = 0; v < V.rows(); ++v)
    if (V(v, 1) > 9 || V(v, 0) < 1 || V(v, 0) > 16) { // five spacings from the tangle
      EXPECT_EQ((W.row(v) - before.row(v)).norm(), 0) << "vertex " << v;
    }
}
