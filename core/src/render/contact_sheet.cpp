#include "retarget2d/render/contact_sheet.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace retarget2d {

cv::Mat contact_sheet(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, int columns,
                      int cell) {
  if (images.empty() || columns < 1 || cell < 16) throw std::invalid_argument("contact_sheet: nothing to lay out");
  const int caption_h = captions.empty() ? 0 : std::max(14, cell / 12), pad = std::max(4, cell / 40);
  const int rows = (static_cast<int>(images.size()) + columns - 1) / columns;
  const int cw = cell + 2 * pad, ch = cell + 2 * pad + caption_h;
  cv::Mat sheet(rows * ch, columns * cw, CV_8UC3, cv::Scalar(255, 255, 255));
  for (size_t i = 0; i < images.size(); ++i) {
    const cv::Mat& im = images[i];
    const double s = std::min(static_cast<double>(cell) / im.cols, static_cast<double>(cell) / im.rows);
    const cv::Size size(std::max(1, static_cast<int>(im.cols * s)), std::max(1, static_cast<int>(im.rows * s)));
    cv::Mat scaled;
    cv::resize(im, scaled, size, 0, 0, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    const int x0 = static_cast<int>(i) % columns * cw + pad + (cell - size.width) / 2;
    const int y0 = static_cast<int>(i) / columns * ch + pad + (cell - size.height); // bottom-aligned: one ground
    cv::Mat dst = sheet(cv::Rect(x0, y0, size.width, size.height));
    if (scaled.channels() == 4) {
      for (int y = 0; y < scaled.rows; ++y)
        for (int x = 0; x < scaled.cols; ++x) {
          const cv::Vec4b p = scaled.at<cv::Vec4b>(y, x);
          cv::Vec3b& q = dst.at<cv::Vec3b>(y, x);
          for (int c = 0; c < 3; ++c) q[c] = static_cast<uchar>((p[c] * p[3] + q[c] * (255 - p[3]) + 127) / 255);
        }
    } else {
      scaled.copyTo(dst);
    }
    if (i < captions.size() && !captions[i].empty()) {
      double font = caption_h / 30.0;
      int base = 0;
      cv::Size t = cv::getTextSize(captions[i], cv::FONT_HERSHEY_SIMPLEX, font, 1, &base);
      if (t.width > cell) { // a long caption shrinks to its cell rather than run into the next one
        font *= static_cast<double>(cell) / t.width;
        t = cv::getTextSize(captions[i], cv::FONT_HERSHEY_SIMPLEX, font, 1, &base);
      }
      const cv::Point at(static_cast<int>(i) % columns * cw + (cw - t.width) / 2,
                         static_cast<int>(i) / columns * ch + ch - pad - base / 2);
      cv::putText(sheet, captions[i], at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
  }
  return sheet;
}

} // namespace retarget2d
