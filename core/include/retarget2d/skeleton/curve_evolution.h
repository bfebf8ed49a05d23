#pragma once
#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Discrete curve evolution (Latecki and Lakaemper): removes, one at a time, the vertex of least relevance
//   K = beta * l1 * l2 / (l1 + l2)
// (beta the turn angle at the vertex, l1 and l2 its two edges' lengths over the perimeter), so the
// polygon keeps its most significant corners: animals' feet, muzzle, tail tip, ears. Relevance is
// scale-free, so the same shape at any resolution evolves the same way; ties go to the vertex farther from
// the centroid, so the same shape mirrored or turned evolves the same way too.
//   P         #P by 2 closed polygon (not repeating its first point)
//   vertices   stop when this many remain (at least 3)
//   relevance  or before removing a vertex more relevant than this (0: never)
//   returns    the indices into P of the remaining vertices, in order along P
std::vector<int> curve_evolution(const Eigen::MatrixX2d& P, int vertices, double relevance = 0);

// Whether each of `kept` (indices into P, in order) is a convex corner of the polygon they make, for a
// loop of orientation `ccw` (the shape's inside on the left when counter-clockwise in (x, y)).
std::vector<bool> convex_corners(const Eigen::MatrixX2d& P, const std::vector<int>& kept, bool ccw);

} // namespace retarget2d
