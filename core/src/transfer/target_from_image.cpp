#include "retarget2d/transfer/target_from_image.h"

#include "retarget2d/error.h"
#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/transfer/leg_slits.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace retarget2d {

TargetCharacter target_from_image(const Image& image, const std::string& name, const TargetOptions& o) {
  MeshOptions options;
  options.triangles = o.triangles;
  TargetCharacter out;
  try {
    const ForegroundMask whole = foreground_mask(image);
    const Skeleton first = skeleton_from_mask(whole.coverage);
    LegSlits slits;
    if (o.slits) slits = leg_slits(whole.mask, first, body_plan(first), image.bgra, o.flanks);
    out.stems = slits.stems;
    out.flanks = slits.flanks;
    out.slit_pixels = slits.mask.empty() ? 0 : cv::countNonZero(slits.mask);
    ForegroundMask cut = whole;
    if (out.slit_pixels > 0) {
      cut.mask = whole.mask.clone();
      cut.mask.setTo(0, slits.mask);
      // A slit running close along the outline can cut off a sliver: keep the body's piece only (4-connected,
      // as the outline tracing sees pieces).
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(cut.mask, labels, stats, centroids, 4, CV_32S);
      int best = 1;
      for (int i = 2; i < n; ++i)
        if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
      cut.mask = labels == best;
    }
    out.mesh = mesh_from_foreground(cut, image.bgra.cols, image.bgra.rows, options);
    out.skeleton = first;
    // The texture is the drawing's own channels, copied (the caller's image stays as it was), with two
    // changes where needed: without its own alpha, the mask softened by about a pixel, as a drawing's own
    // alpha would be; a silhouette in flat white (MPEG-7's masks are white on black), which would vanish on
    // the white its frames are shown on, drawn mid grey, as the contact sheet shows a reference without one.
    std::vector<cv::Mat> channels;
    cv::split(image.bgra, channels);
    if (whole.source != ForegroundMask::Source::Alpha) cv::GaussianBlur(whole.mask, channels[3], cv::Size(), 0.7);
    cv::Scalar mean, spread;
    cv::meanStdDev(image.bgra, mean, spread, whole.mask);
    if (std::min({mean[0], mean[1], mean[2]}) > 235 && std::max({spread[0], spread[1], spread[2]}) < 8)
      for (int c = 0; c < 3; ++c) channels[static_cast<size_t>(c)].setTo(128);
    cv::merge(channels, out.texture);
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(name, 0) == 0) throw;
    rethrow_with_file(name, e);
  }
  return out;
}

} // namespace retarget2d
