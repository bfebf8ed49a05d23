#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// A picture of `skeleton` over the character: bones as green polylines, nodes as dots labelled A (red),
// C (amber) or E (blue), scaled so the picture's longer side is `max_side` pixels.
//   image  BGRA (CV_8UC4) the skeleton's pixel coordinates refer to
cv::Mat skeleton_overlay(const cv::Mat& image, const Skeleton& skeleton, int max_side = 1200);

// Draws `skeleton` as skeleton_overlay does onto `picture` (BGR), whose pixels are the skeleton's times `scale`.
void draw_skeleton(cv::Mat& picture, const Skeleton& skeleton, double scale);

} // namespace retarget2d
