#include "commands.h"

#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/render/skeleton_overlay.h"
#include "retarget2d/skeleton/skeleton_from_file.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <iostream>

namespace retarget2d::cli {

int skeleton_command(const SkeletonArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  check_writable(args.output);
  if (!args.overlay.empty()) check_writable(args.overlay);
  SkeletonOptions options;
  options.corners = args.corners;
  const FileSkeleton found = skeleton_from_file(args.input, options, args.image);
  write_skeleton(found.skeleton, args.output);
  if (!args.overlay.empty()) {
    cv::Mat picture = found.picture;
    if (picture.empty()) { // a skeleton file on its own: a blank page around it
      double w = 1, h = 1;
      for (const auto& n : found.skeleton.nodes) w = std::max(w, n.x + 20), h = std::max(h, n.y + 20);
      picture = cv::Mat(static_cast<int>(h), static_cast<int>(w), CV_8UC4, cv::Scalar(0, 0, 0, 0));
    }
    write_image(skeleton_overlay(picture, found.skeleton), args.overlay);
  }
  if (args.json) {
    int a = 0, c = 0, e = 0;
    for (const auto& n : found.skeleton.nodes) ++(n.label == 'A' ? a : n.label == 'C' ? c : e);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << nlohmann::json{{"input", args.input},
                                {"output", args.output},
                                {"nodes", found.skeleton.nodes.size()},
                                {"A", a},
                                {"C", c},
                                {"E", e},
                                {"bones", found.skeleton.bones.size()},
                                {"seconds", seconds}}
                     .dump()
              << "\n";
  }
  return 0;
}

} // namespace retarget2d::cli
