#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace retarget2d {

// Images larger than this are refused: a character drawing is a few thousand pixels a side, and the masks,
// distance transforms and rasterisations of later stages hold several copies of the image.
constexpr int kMaxImageSide = 16384;
constexpr long long kMaxImagePixels = 100'000'000;

struct Image {
  cv::Mat bgra;           // height by width, CV_8UC4
  bool has_alpha = false; // the file carried an alpha channel or GIF transparency
};

// Reads PNG through libpng (its warnings kept quiet), JPEG, BMP and TIFF through OpenCV and GIF through
// giflib (first frame; OpenCV 4.6 reads no GIF). 16-bit images are scaled to 8 bits. Throws InputError
// naming the file when it is missing, unreadable, empty or over the size limits.
Image read_image(const std::string& path);

} // namespace retarget2d
