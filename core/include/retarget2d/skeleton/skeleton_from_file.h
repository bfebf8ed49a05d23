#pragma once
#include "retarget2d/skeleton/skeleton_from_mask.h"

#include <opencv2/core.hpp>
#include <string>

namespace retarget2d {

// A character's skeleton with what it was found on.
struct FileSkeleton {
  Skeleton skeleton;
  cv::Mat picture; // BGRA to draw it over: the image, the rasterised mesh, or empty for a skeleton file
  cv::Mat mask;    // CV_8U silhouette (empty for a skeleton file)
};

// The skeleton of whatever `path` holds, by extension: an image (its foreground), a mesh (.obj, .off,
// .ply: its faces rasterised) or a skeleton given by hand (.json, validated; `image`, when not empty, is
// the character it belongs to: its points must lie inside its silhouette, within 2 % of its size).
// Throws InputError naming the file.
FileSkeleton skeleton_from_file(const std::string& path, const SkeletonOptions& options = {},
                                const std::string& image = "");

} // namespace retarget2d
