#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/match_json.h"
#include "retarget2d/matching/paper_matcher.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "retarget2d/motion/motion_joints.h"
#include "retarget2d/render/match_overlay.h"
#include "retarget2d/skeleton/skeleton_from_file.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace retarget2d::cli {
namespace {

// One side of a match: its skeleton and the picture to draw it on. A SEQUENCE folder gives its base pose's
// corrected skeleton (the motion's joints) and its image.png, or its rasterised base mesh.
FileSkeleton character(const std::string& path) {
  if (!std::filesystem::is_directory(path)) return skeleton_from_file(path);
  const Sequence sequence = read_sequence(path);
  FileSkeleton out;
  try {
    out.skeleton = motion_joints(sequence).corrected.skeleton;
  } catch (const InputError& e) {
    rethrow_with_file(path, e);
  }
  const std::string image = path + "/image.png";
  if (std::filesystem::exists(image)) {
    out.picture = read_image(image).bgra;
  } else {
    cv::cvtColor(mesh_mask(sequence.base), out.picture, cv::COLOR_GRAY2BGRA);
  }
  return out;
}

// A blank page around a skeleton given on its own.
cv::Mat page(const FileSkeleton& f) {
  if (!f.picture.empty()) return f.picture;
  double w = 1, h = 1;
  for (const auto& n : f.skeleton.nodes) w = std::max(w, n.x + 20), h = std::max(h, n.y + 20);
  return cv::Mat(static_cast<int>(h), static_cast<int>(w), CV_8UC4, cv::Scalar(0, 0, 0, 0));
}

} // namespace

int match_command(const MatchArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  check_writable(args.output);
  if (!args.overlay.empty()) check_writable(args.overlay);
  const FileSkeleton reference = character(args.reference), target = character(args.target);
  if (reference.skeleton.nodes.empty()) throw InputError(args.reference + ": the skeleton has no node");
  if (target.skeleton.nodes.empty()) throw InputError(args.target + ": the skeleton has no node");
  MatchOptions options;
  options.eta = args.eta, options.gamma = args.gamma;
  if (!args.pairs.empty()) options.fixed = read_pairs(args.pairs, reference.skeleton, target.skeleton);
  SkeletonMatch m;
  try {
    m = args.matcher == "paper" ? match_skeletons_paper(reference.skeleton, target.skeleton, options)
                                : match_skeletons(reference.skeleton, target.skeleton, options);
  } catch (const InputError& e) {
    rethrow_with_file(args.pairs, e);
  }
  write_match(reference.skeleton, target.skeleton, m, options, args.output);
  if (!args.overlay.empty())
    write_image(match_overlay(page(reference), reference.skeleton, page(target), target.skeleton, m), args.overlay);
  if (args.json) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << nlohmann::json{{"reference", args.reference}, {"target", args.target},      {"output", args.output},
                                {"pairs", m.pairs.size()},     {"confidence", m.confidence}, {"measure_c", m.measure_c},
                                {"seconds", seconds}}
                     .dump()
              << "\n";
  }
  return 0;
}

} // namespace retarget2d::cli
