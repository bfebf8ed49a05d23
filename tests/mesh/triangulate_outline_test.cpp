#include "retarget2d/error.h"
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/mesh/mesh_quality.h"
#include "retarget2d/mesh/triangulate_outline.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

Outline ring() {
  Outline o;
  Eigen::MatrixX2d outer(4, 2), hole(4, 2);
  outer << 0, 0, 100, 0, 100, 60, 0, 60;
  hole << 30, 20, 30, 40, 70, 40, 70, 20;
  o.loops = {outer, hole};
  return o;
}

// Distance from p to the polygon's edges.
double distance_to_loops(const Outline& o, const Eigen::RowVector2d& p) {
  double best = INFINITY;
  for (const auto& L : o.loops)
    for (Eigen::Index i = 0; i < L.rows(); ++i) {
      const Eigen::RowVector2d a = L.row(i), b = L.row((i + 1) % L.rows());
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
  return best;
}

} // namespace

TEST(TriangulateOutline, QualityMeshOfARingKeepsTheHole) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  TriangulateOptions opt;
  opt.max_edge = 8;
  triangulate_outline(ring(), opt, V, F);
  const Mesh mesh = mesh_from_matrices(V, F);
  const MeshQuality q = mesh_quality(mesh, 20.7);
  EXPECT_EQ(q.components, 1);
  EXPECT_EQ(q.boundary_loops, 2);
  EXPECT_EQ(q.holes, 1);
  EXPECT_TRUE(q.manifold);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.below_min_angle, 0);
  EXPECT_GE(q.smallest_angle, 20.7 - 1e-6);
  EXPECT_NEAR(q.area, 100 * 60 - 40 * 20, 1e-6);
  // Every boundary vertex lies on the outline.
  for (const auto v : mesh.vertices()) {
    if (mesh.is_boundary(v)) {
      EXPECT_LT(distance_to_loops(ring(), V.row(v.idx())), 1e-9);
    }
  }
  // The size bound holds.
  for (const auto e : mesh.edges()) EXPECT_LE(mesh.calc_edge_length(e), 8 + 1e-9);
}

TEST(TriangulateOutline, SharpInputCornersStayAsDrawn) {
  Outline o;
  Eigen::MatrixX2d spike(3, 2);
  spike << 0, 0, 100, 4, 0, 8; // a 4.6 degree tip
  o.loops = {spike};
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  triangulate_outline(o, {}, V, F);
  const MeshQuality q = mesh_quality(mesh_from_matrices(V, F), 20.7);
  EXPECT_LT(q.smallest_angle, 20.7);
  EXPECT_LT(q.below_min_angle, q.triangles / 4); // only triangles at the tip
  EXPECT_NEAR(q.area, 400, 1e-6);
}

TEST(TriangulateOutline, HigherAnglesNeedABudgetAndRespectIt) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  TriangulateOptions opt;
  opt.min_angle = 28;
  EXPECT_THROW(triangulate_outline(ring(), opt, V, F), InputError);
  opt.max_vertices = 100000;
  opt.max_edge = 10;
  triangulate_outline(ring(), opt, V, F);
  EXPECT_GE(mesh_quality(mesh_from_matrices(V, F), 28).smallest_angle, 28 - 1e-6);
}
