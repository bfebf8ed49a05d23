#pragma once
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace retarget2d {

// Writes frames as an MP4 video (OpenCV's video writer, MPEG-4 part 2), whole or not at all. Transparent
// pixels are composited over white: a video has no alpha. Throws InputError when the path cannot be
// written or the writer cannot encode, std::invalid_argument for frames not BGRA or not of one size.
//   frames  all the same size, BGRA (CV_8UC4)
void write_mp4(const std::vector<cv::Mat>& frames, const std::string& path, double fps = 24);

// Writes frames as a looping animated GIF (giflib), one 255-colour palette for every frame (so colours do
// not shimmer) and a transparent background, whole or not at all. Throws InputError when the path cannot be written.
void write_gif(const std::vector<cv::Mat>& frames, const std::string& path, double fps = 24);

// A BGRA image composited over an opaque background colour (BGR).
cv::Mat over_background(const cv::Mat& bgra, const cv::Scalar& background = cv::Scalar(255, 255, 255));

} // namespace retarget2d
