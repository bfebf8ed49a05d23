#pragma once
// A bending strip shared by the motion tests.
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/mesh/mesh.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace retarget2d::test {

// A 100 by 20 strip, a regular grid of 2 by 2 squares cut into triangles.
inline Sequence strip() {
  const int nx = 51, ny = 11;
  Eigen::MatrixX2d V(nx * ny, 2);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) V.row(j * nx + i) << 2.0 * i, 2.0 * j;
  Eigen::MatrixX3i F(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;
      F.row(f++) << a, b, c;
      F.row(f++) << a, c, d;
    }
  Sequence s;
  s.base = mesh_from_matrices(V, F);
  return s;
}

// The strip's right half turned by `angle` about the hinge (50, 10), the column of vertices at it halfway.
inline Eigen::MatrixX2d bent(const Eigen::MatrixX2d& V, double angle) {
  Eigen::MatrixX2d out = V;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const double w = std::clamp((V(v, 0) - 49) / 2, 0.0, 1.0), a = w * angle;
    const Eigen::Vector2d d = V.row(v).transpose() - Eigen::Vector2d(50, 10);
    out.row(v) = (Eigen::Vector2d(50, 10) + Eigen::Rotation2Dd(a) * d).transpose();
  }
  return out;
}

} // namespace retarget2d::test
