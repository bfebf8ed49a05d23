#pragma once
#include "retarget2d/mesh/mesh.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// A picture of `mesh` over the image it was cut from: the image composited on a light checkerboard,
// edges in blue, boundary loops in red, triangles under `min_angle` degrees filled orange. The picture
// is scaled so its longer side is `max_side` pixels, so small silhouettes stay legible.
//   image  height by width CV_8UC4 (BGRA), the mesh's pixel coordinates refer to it
cv::Mat mesh_overlay(const cv::Mat& image, const Mesh& mesh, double min_angle, int max_side = 1200);

} // namespace retarget2d
