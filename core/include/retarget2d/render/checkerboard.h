#pragma once
#include <opencv2/core.hpp>

namespace retarget2d {

// A BGRA picture composited over a light checkerboard (BGR), so transparent parts read as transparent.
cv::Mat on_checkerboard(const cv::Mat& bgra);

} // namespace retarget2d
