#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <vector>

namespace retarget2d {

// The circle of the paper's label test around a node: `factor` times its half-thickness (so it scales with
// the drawing, not with pixels), at most half its shortest bone, and never under `min_radius`.
double label_circle(const Skeleton& skeleton, const Skeleton::Node& node, double factor, double min_radius);

// Labels every node by the paper's circle test (method 2.1): on the node's label circle, count the skeleton
// lines crossing it: 1 E, 2 C, more A (none: E).
void label_by_circles(Skeleton& skeleton, double factor, double min_radius);

// The directions, in degrees in [0, 360) in image axes (0 = +x, 90 = +y, down), in which the bones at node
// `id` leave it: towards each bone's point at the label circle (its far end when shorter). Method eq. 3.
std::vector<double> leaving_angles(const Skeleton& skeleton, int id, double factor, double min_radius);

} // namespace retarget2d
