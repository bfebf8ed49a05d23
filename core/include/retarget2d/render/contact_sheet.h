#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace retarget2d {

// Many pictures on one page, `columns` across, each scaled to fit a `cell` by `cell` square and
// composited on white, with its caption under it (captions may be empty or fewer than the pictures).
//   images  each BGRA (CV_8UC4) or BGR (CV_8UC3)
cv::Mat contact_sheet(const std::vector<cv::Mat>& images, const std::vector<std::string>& captions, int columns,
                      int cell = 320);

} // namespace retarget2d
