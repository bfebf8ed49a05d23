#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace retarget2d {

// The boundary of a silhouette as simple polygons, in image pixel coordinates (pixel corners at integers,
// so a polygon's area is the pixel count it covers).
struct Outline {
  // loops[0]: the outer boundary, counter-clockwise in (x, y) (positive signed area).
  // loops[1..]: one per hole, clockwise. Each loop is #P by 2, not repeating its first point.
  std::vector<Eigen::MatrixX2d> loops;
};

// Traces the boundary of `mask` (CV_8U, nonzero inside; one 8-connected component, as foreground_mask makes)
// and simplifies it by Douglas-Peucker with `tolerance` pixels (0: the traced loops as they are, through
// the midpoints of the pixel edges). Where the simplified loops would touch or
// cross (two legs a pixel apart), the tolerance is reduced until they do not; one-pixel spurs that no
// tolerance separates are opened away. Throws InputError when no simple outline exists.
Outline outline_from_mask(const cv::Mat& mask, double tolerance);

// Signed area of a closed polygon P (#P by 2): positive when counter-clockwise in (x, y).
double signed_area(const Eigen::MatrixX2d& P);

// True when no two edges of the loops touch or cross, other than consecutive edges of one loop at their
// shared corner.
bool loops_are_simple(const std::vector<Eigen::MatrixX2d>& loops);

} // namespace retarget2d
