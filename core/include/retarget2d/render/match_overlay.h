#pragma once
#include "retarget2d/matching/match_skeletons.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// The two characters side by side, reference on the left, each with its skeleton and A/C/E labels, its
// body frame (the trunk in magenta, an arrow to the ground), and a line between each matched pair coloured
// by confidence (red 0 to green 1). Each side is `side` pixels on its longer edge.
//   reference_picture, target_picture  BGRA the skeletons' pixel coordinates refer to
cv::Mat match_overlay(const cv::Mat& reference_picture, const Skeleton& reference, const cv::Mat& target_picture,
                      const Skeleton& target, const SkeletonMatch& match, int side = 700);

} // namespace retarget2d
