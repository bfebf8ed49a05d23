#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace retarget2d {

// The cotangent Laplacian of a 2D triangle mesh, libigl's sign convention: L(i,j) = (cot a + cot b) / 2
// over the angles opposite edge ij, L(i,i) = -sum of row i, so L is negative semi-definite.
//   V  #V by 2 positions
//   F  #F by 3 vertex indices
//   returns #V by #V sparse
Eigen::SparseMatrix<double> cotan_laplacian(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

// The lumped (barycentric) mass matrix: a third of the area of each triangle at each of its corners.
//   returns #V by #V diagonal, as a vector
Eigen::VectorXd lumped_mass(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

// Signed area of every triangle, positive when counter-clockwise in (x, y).
//   returns #F
Eigen::VectorXd signed_areas(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

} // namespace retarget2d
