#pragma once
#include "retarget2d/mesh/outline.h"

#include <Eigen/Core>
#include <cstddef>

namespace retarget2d {

// The guaranteed bound of CGAL's Delaunay refiner (Ruppert / Shewchuk): the smallest angle it always
// reaches, except at sharper input corners, which stay as they are.
constexpr double kGuaranteedMinAngle = 20.7;

struct TriangulateOptions {
  double max_edge = 0;                    // upper bound on triangle edge length, pixels; 0 for none
  double min_angle = kGuaranteedMinAngle; // degrees
  // Above kGuaranteedMinAngle refinement may not terminate: it stops with an InputError past this many
  // vertices instead of hanging. 0 leaves it unbounded (only allowed up to the guaranteed angle).
  std::size_t max_vertices = 0;
};

// Constrained Delaunay triangulation of the inside of `outline` (holes left out) refined to quality by
// Delaunay refinement. Vertices inserted on the outline stay on it.
//   V  #V by 2 vertex positions, pixels
//   F  #F by 3 triangles, counter-clockwise in (x, y)
void triangulate_outline(const Outline& outline, const TriangulateOptions& options, Eigen::MatrixX2d& V,
                         Eigen::MatrixX3i& F);

} // namespace retarget2d
