#include "retarget2d/render/checkerboard.h"

#include <algorithm>

namespace retarget2d {

cv::Mat on_checkerboard(const cv::Mat& bgra) {
  CV_Assert(bgra.type() == CV_8UC4);
  cv::Mat out(bgra.size(), CV_8UC3);
  const int cell = std::max(8, std::max(bgra.cols, bgra.rows) / 64);
  for (int r = 0; r < bgra.rows; ++r)
    for (int c = 0; c < bgra.cols; ++c) {
      const cv::Vec4b p = bgra.at<cv::Vec4b>(r, c);
      const double a = p[3] / 255.0, bg = ((r / cell + c / cell) % 2) ? 235 : 250;
      out.at<cv::Vec3b>(r, c) =
          cv::Vec3b(static_cast<uchar>(a * p[0] + (1 - a) * bg), static_cast<uchar>(a * p[1] + (1 - a) * bg),
                    static_cast<uchar>(a * p[2] + (1 - a) * bg));
    }
  return out;
}

} // namespace retarget2d
