#pragma once
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/motion/part_borders.h"
#include "retarget2d/skeleton/skeleton.h"

#include <opencv2/core.hpp>
#include <vector>

namespace retarget2d {

// A picture of a reference's near-rigid parts (paper Fig. 4): each part's faces in its own colour, joint
// borders in orange, sliding seams in grey, and the skeleton over them with its A/C/E labels, scaled so the
// longer side is `max_side` pixels.
//   mesh   base pose in image pixels
//   parts    #F part per face
//   borders  part_borders (drawn from their segments)
cv::Mat parts_overlay(const Mesh& mesh, const Eigen::VectorXi& parts, const std::vector<PartBorder>& borders,
                      const Skeleton& skeleton, int max_side = 1200);

// The same parts and borders without the skeleton, as a BGRA picture of `size` (the mesh's pixels times
// `scale`), transparent off the mesh: to texture the mesh with, so the parts move with it.
cv::Mat parts_picture(const Mesh& mesh, const Eigen::VectorXi& parts, const std::vector<PartBorder>& borders,
                      double scale, cv::Size size);

} // namespace retarget2d
