#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace retarget2d {

// Writes an image (PNG, JPEG... by extension, through OpenCV) whole or not at all. Throws InputError when
// the path cannot be written.
void write_image(const cv::Mat& image, const std::string& path);

} // namespace retarget2d
