#pragma once
#include <Eigen/Core>

namespace retarget2d {

// Inverse edge matrix of every base triangle: O^-1 with O = [v2 - v1, v3 - v1] (method eq. 1), computed once
// per sequence so each frame's gradients are one product per face.
//   V0  #V by 2 base positions
//   F   #F by 3 vertex indices
// Returns #F by 4, O^-1 row-major (a, b, c, d for [a b; c d]); a degenerate triangle gives a row of zeros.
Eigen::MatrixX4d edge_matrix_inverses(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F);

// Deformation gradient F = O' O^-1 of every triangle for positions V (method eq. 1), all faces in one
// vectorised pass.
//   inverses  #F by 4 from edge_matrix_inverses
//   F         #F by 3 vertex indices
//   V         #V by 2 positions in one frame
// Returns #F by 4, row-major 2 by 2 gradients.
Eigen::MatrixX4d deformation_gradients(const Eigen::MatrixX4d& inverses, const Eigen::MatrixX3i& F,
                                       const Eigen::MatrixX2d& V);

} // namespace retarget2d
