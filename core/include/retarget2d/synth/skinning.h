#pragma once
#include "retarget2d/synth/anatomy.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Which segment of `anatomy` each point lies on as drawn: among the capsules (with their outline) that
// cover it, one of the topmost layer (near legs over the body over far legs), the deepest inside; the
// nearest capsule when none covers it.
//   P  #P by 2 points, body lengths
//   returns #P segment indices
std::vector<int> segment_owners(const Anatomy& anatomy, const Eigen::MatrixX2d& P);

// Smooth skinning weights: every vertex starts bound wholly to its owner segment, then the binding flows
// over the mesh like heat for time sigma^2 (one implicit step, (M - sigma^2 L) W = M W0), so weights blend
// over about sigma across a joint but never across the gap between two legs, and every row sums to 1.
//   V       #V by 2 rest positions
//   F       #F by 3 triangles
//   owners  #V segment indices in [0, segments)
//   sigma   blending distance, in V's units
//   returns #V by segments
Eigen::MatrixXd diffused_weights(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const std::vector<int>& owners,
                                 int segments, double sigma);

// 2 by 3 affine map [A | t] of a point: A x + t.
using Affine2 = Eigen::Matrix<double, 2, 3>;

// For each segment, the map taking the rest anatomy to `posed` (the same segments): the segment turns
// about its start and moves with it, and stretches along its rest axis by its length ratio while it
// thins across by the inverse (squash and stretch keeps its area).
std::vector<Affine2> segment_transforms(const Anatomy& rest, const Anatomy& posed);

// Linear blend skinning: row i of the result is sum_j W(i, j) (A_j V(i)^T + t_j).
//   V  #V by 2, W  #V by #T
Eigen::MatrixX2d blend_skinning(const Eigen::MatrixX2d& V, const Eigen::MatrixXd& W, const std::vector<Affine2>& T);

} // namespace retarget2d
