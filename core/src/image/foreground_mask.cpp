#include "retarget2d/image/foreground_mask.h"

#include "retarget2d/error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <vector>

namespace retarget2d {
namespace {

// Alpha counts when at least this fraction of pixels is transparent; an opaque alpha channel says nothing.
constexpr double kMeaningfulAlphaFraction = 0.001;
// A colour difference from the background under this (out of 255) is never foreground: JPEG noise and
// paper texture stay background even when Otsu's threshold, on a nearly uniform image, falls lower.
constexpr double kMinColourDifference = 24;
// A character that fills more of its image than this has no outline to trace.
constexpr double kMaxForegroundFraction = 0.995;
// A mark enclosing more than this many times its own area is a drawing's strokes, not its filled shape (a
// filled silhouette's holes, an eye or the gap inside a curled tail, add a few percent).
constexpr double kStrokeEnclosure = 2;
// Fewer foreground pixels than this cannot carry a mesh of quality triangles.
constexpr double kMinForegroundPixels = 64;

// The opaque pixels (alpha over half), or an empty Mat when too few pixels are transparent for the alpha
// channel to say where the character is.
cv::Mat alpha_mask(const cv::Mat& bgra) {
  cv::Mat alpha, mask;
  cv::extractChannel(bgra, alpha, 3);
  cv::threshold(alpha, mask, 127, 255, cv::THRESH_BINARY);
  const double transparent = static_cast<double>(mask.total() - cv::countNonZero(mask)) / mask.total();
  return transparent >= kMeaningfulAlphaFraction ? mask : cv::Mat();
}

// Per-channel median of the one-pixel frame of the image.
cv::Vec3b border_colour(const cv::Mat& bgr) {
  std::vector<uchar> channel[3];
  auto add = [&](int r, int c) {
    const cv::Vec3b& p = bgr.at<cv::Vec3b>(r, c);
    for (int k = 0; k < 3; ++k) channel[k].push_back(p[k]);
  };
  for (int c = 0; c < bgr.cols; ++c) add(0, c), add(bgr.rows - 1, c);
  for (int r = 1; r + 1 < bgr.rows; ++r) add(r, 0), add(r, bgr.cols - 1);
  cv::Vec3b out;
  for (int k = 0; k < 3; ++k) {
    auto mid = channel[k].begin() + channel[k].size() / 2;
    std::nth_element(channel[k].begin(), mid, channel[k].end());
    out[k] = *mid;
  }
  return out;
}

// How far each pixel's colour is from the background's (the median of the image border): the largest
// channel difference, so a red character on a green background counts as much as black on white.
cv::Mat colour_difference(const cv::Mat& bgra) {
  cv::Mat bgr;
  cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
  const cv::Vec3b bg = border_colour(bgr);
  cv::Mat diff;
  cv::absdiff(bgr, cv::Scalar(bg[0], bg[1], bg[2]), diff);
  std::vector<cv::Mat> ch;
  cv::split(diff, ch);
  return cv::max(cv::max(ch[0], ch[1]), ch[2]);
}

// Foreground where the difference passes Otsu's threshold on it (never under kMinColourDifference);
// `otsu` gets the threshold used.
cv::Mat colour_mask(const cv::Mat& d, double& otsu) {
  cv::Mat mask;
  otsu = std::max(kMinColourDifference, cv::threshold(d, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU));
  cv::threshold(d, mask, otsu, 255, cv::THRESH_BINARY);
  return mask;
}

// `mask` with every hole filled: what its outer outline encloses.
cv::Mat enclosed(const cv::Mat& mask) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::floodFill(padded, cv::Point(0, 0), 128);
  return (padded != 128)(cv::Rect(1, 1, mask.cols, mask.rows));
}

// A character drawn in strokes on paper (a child's drawing, a sketch): the region its strokes enclose.
// Strokes fade where the pen went light, so ink counts from half the threshold that found the darkest of
// them; the strokes grow by half a percent of the image, bridging gaps where one stops short of the
// next, the inside is filled, and the region shrinks back by as much (a closing of the filled region: closing
// the thin strokes alone leaves their gaps open).
cv::Mat stroke_region(const cv::Mat& d, double otsu) {
  cv::Mat ink;
  cv::threshold(d, ink, std::max(kMinColourDifference, 0.5 * otsu), 255, cv::THRESH_BINARY);
  const int k = 2 * std::max(1, static_cast<int>(0.005 * std::max(d.cols, d.rows))) + 1;
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  cv::dilate(ink, ink, disc);
  cv::Mat region;
  cv::erode(enclosed(ink), region, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
  return region;
}

// Fills the background components enclosed by the character that are smaller than `max_area`. Background
// is 4-connected, the complement of 8-connected foreground, so a diagonal gap in the outline seals a hole.
void fill_small_holes(cv::Mat& mask, double max_area, int& filled, int& kept) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat background = padded == 0;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4, CV_32S);
  const int outside = labels.at<int>(0, 0);
  std::vector<uchar> fill(n, 0);
  for (int i = 1; i < n; ++i) {
    if (i == outside) continue;
    if (stats.at<int>(i, cv::CC_STAT_AREA) < max_area)
      fill[i] = 1, ++filled;
    else
      ++kept;
  }
  for (int r = 0; r < mask.rows; ++r) {
    const int* l = labels.ptr<int>(r + 1) + 1;
    uchar* m = mask.ptr<uchar>(r);
    for (int c = 0; c < mask.cols; ++c)
      if (fill[l[c]]) m[c] = 255;
  }
}

bool touches_border(const cv::Mat& mask) {
  const int last_row = mask.rows - 1, last_col = mask.cols - 1;
  return cv::countNonZero(mask.row(0)) || cv::countNonZero(mask.row(last_row)) || cv::countNonZero(mask.col(0)) ||
         cv::countNonZero(mask.col(last_col));
}

} // namespace

cv::Mat largest_component(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) best = i, best_area = stats.at<int>(i, cv::CC_STAT_AREA);
  if (best == 0) return cv::Mat::zeros(mask.size(), CV_8U);
  return labels == best;
}

ForegroundMask foreground_mask(const Image& image, const MaskOptions& options) {
  ForegroundMask out;
  cv::Mat raw = image.has_alpha ? alpha_mask(image.bgra) : cv::Mat();
  const bool use_alpha = !raw.empty();
  out.source = use_alpha ? ForegroundMask::Source::Alpha : ForegroundMask::Source::Colour;
  cv::Mat mark; // the largest component of raw, once found
  if (!use_alpha) {
    const cv::Mat d = colour_difference(image.bgra);
    double otsu = 0;
    raw = colour_mask(d, otsu);
    mark = largest_component(raw);
    // Strokes, not a filled shape: what the strokes enclose is more than twice the largest mark itself.
    const cv::Mat region = largest_component(stroke_region(d, otsu));
    if (cv::countNonZero(region) > kStrokeEnclosure * cv::countNonZero(mark))
      raw = mark = region, out.source = ForegroundMask::Source::Strokes;
  }

  const double raw_count = cv::countNonZero(raw);
  if (raw_count < kMinForegroundPixels)
    throw InputError(use_alpha ? "no foreground: the image is transparent everywhere"
                               : "no foreground: nothing differs from the background colour of the border");
  if (raw_count > kMaxForegroundFraction * static_cast<double>(raw.total()))
    throw InputError("the foreground covers the whole image: nothing to outline");

  out.mask = mark.empty() ? largest_component(raw) : mark;
  const double area = cv::countNonZero(out.mask);
  fill_small_holes(out.mask, options.fill_hole_fraction * area, out.holes_filled, out.holes_kept);
  out.area = cv::countNonZero(out.mask);
  if (out.area < kMinForegroundPixels)
    throw InputError("no foreground large enough to mesh (the largest part has " +
                     std::to_string(static_cast<int>(out.area)) + " pixels)");
  out.touches_border = touches_border(out.mask);
  out.coverage = out.mask.clone();
  if (use_alpha) {
    cv::Mat alpha, grown, shrunk;
    cv::extractChannel(image.bgra, alpha, 3);
    const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::dilate(out.mask, grown, square);
    cv::erode(out.mask, shrunk, square);
    alpha.copyTo(out.coverage, grown & ~shrunk);
  }
  return out;
}

} // namespace retarget2d
