#include "retarget2d/skeleton/skeleton_from_file.h"

#include "retarget2d/error.h"
#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/mesh_io.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/mesh/mesh_mask.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>

namespace retarget2d {
namespace {

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The character of an image: its picture and foreground (and, in `coverage`, the foreground's coverage).
FileSkeleton character(const std::string& path, cv::Mat* coverage = nullptr) {
  FileSkeleton out;
  const Image image = read_image(path);
  try {
    ForegroundMask fg = foreground_mask(image);
    out.mask = fg.mask;
    if (coverage) *coverage = fg.coverage;
  } catch (const InputError& e) {
    rethrow_with_file(path, e);
  }
  out.picture = image.bgra;
  return out;
}

} // namespace

FileSkeleton skeleton_from_file(const std::string& path, const SkeletonOptions& options, const std::string& image) {
  const std::string ext = extension(path);
  if (ext == ".json") {
    FileSkeleton out;
    out.skeleton = read_skeleton(path);
    if (!image.empty()) {
      const FileSkeleton owner = character(image);
      const cv::Rect box = cv::boundingRect(owner.mask);
      check_inside(out.skeleton, owner.mask, 0.02 * std::max(box.width, box.height), path);
      out.picture = owner.picture, out.mask = owner.mask;
    }
    return out;
  }
  if (ext == ".obj" || ext == ".off" || ext == ".ply") {
    FileSkeleton out;
    const Mesh mesh = read_mesh(path);
    try {
      out.mask = mesh_mask(mesh);
      out.skeleton = skeleton_from_mask(mesh_coverage(mesh), options);
    } catch (const InputError& e) {
      rethrow_with_file(path, e);
    }
    out.picture = cv::Mat(out.mask.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
    out.picture.setTo(cv::Scalar(200, 200, 200, 255), out.mask);
    return out;
  }
  cv::Mat coverage;
  FileSkeleton out = character(path, &coverage);
  try {
    out.skeleton = skeleton_from_mask(coverage, options);
  } catch (const InputError& e) {
    rethrow_with_file(path, e);
  }
  return out;
}

} // namespace retarget2d
