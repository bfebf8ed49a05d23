#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/match_json.h"
#include "retarget2d/io/run_export.h"
#include "retarget2d/transfer/character_retargeter.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace retarget2d::cli {
namespace {

Beta parse_beta(const std::string& s) {
  if (s == "one") return {};
  if (s == "alpha") return {Beta::Alpha, 1};
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw InputError("--beta " + s + ": must be one, alpha or a positive number");
  return {Beta::Number, v};
}

RunExport parse_formats(const std::string& list) {
  RunExport e;
  e.obj = e.png = e.mp4 = e.gif = false;
  std::stringstream in(list);
  std::string f;
  while (std::getline(in, f, ',')) {
    if (f == "obj")
      e.obj = true;
    else if (f == "png")
      e.png = true;
    else if (f == "mp4")
      e.mp4 = true;
    else if (f == "gif")
      e.gif = true;
    else
      throw InputError("--formats " + list + ": unknown format '" + f + "' (obj, png, mp4, gif)");
  }
  return e;
}

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

int run_command(const RunArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  RetargetOptions options;
  options.beta = parse_beta(args.beta);
  options.root_scale = args.root_scale;
  options.carry_gradients = args.carry_gradients;
  options.matcher = args.matcher;
  options.match.eta = args.eta, options.match.gamma = args.gamma;
  RunExport exports = parse_formats(args.formats);
  options.transfer = args.transfer == "feet" ? Transfer::Feet : Transfer::Rotations;
  if (isatty(fileno(stderr)))
    exports.progress = [](const char* stage, int done, int total) {
      const int width = 30, filled = width * done / std::max(total, 1);
      std::fprintf(stderr, "\r%-6s [%s%s] %d/%d", stage, std::string(static_cast<size_t>(filled), '#').c_str(),
                   std::string(static_cast<size_t>(width - filled), ' ').c_str(), done, total);
      if (done == total) std::fputc('\n', stderr);
    };

  Sequence sequence = read_sequence(args.reference);
  const Image image = read_image(args.target);
  auto t = std::chrono::steady_clock::now();
  TargetOptions target_options;
  target_options.triangles = args.triangles;
  TargetCharacter target = target_from_image(image, args.target, target_options);
  const double target_s = since(t);
  t = std::chrono::steady_clock::now();
  MotionJoints joints;
  try {
    joints = motion_joints(sequence);
  } catch (const InputError& e) {
    rethrow_with_file(args.reference, e);
  }
  const double joints_s = since(t);
  if (!args.pairs.empty()) {
    options.match.fixed = read_pairs(args.pairs, joints.corrected.skeleton, target.skeleton);
    // Checked here so the error names the pairs file, not the target.
    for (const auto& [r, t] : options.match.fixed) {
      const auto has = [](const Skeleton& s, int id) {
        return std::any_of(s.nodes.begin(), s.nodes.end(), [&](const Skeleton::Node& n) { return n.id == id; });
      };
      if (!has(joints.corrected.skeleton, r))
        throw InputError(args.pairs + ": pairs: the reference has no node " + std::to_string(r));
      if (!has(target.skeleton, t))
        throw InputError(args.pairs + ": pairs: the target has no node " + std::to_string(t));
    }
  }

  t = std::chrono::steady_clock::now();
  const cv::Mat texture = target.texture, flanks = target.flanks;
  const std::unique_ptr<Retargeter> rt =
      character_retargeter(std::move(sequence), std::move(target), options, args.reference, args.target, &joints);
  const double prepare_s = since(t);

  exports.flanks = flanks;
  const RunReport report = write_run(*rt, texture, args.output, exports,
                                     {{"target_s", target_s}, {"joints_s", joints_s}, {"prepare_s", prepare_s}});
  if (args.json)
    std::cout << nlohmann::json{{"reference", args.reference},
                                {"target", args.target},
                                {"output", args.output},
                                {"frames", report.frames},
                                {"flipped_triangles", report.flipped},
                                {"solve_ms", report.solve_ms},
                                {"seconds", since(start)}}
                     .dump()
              << "\n";
  else
    std::cerr << "wrote " << args.output << " (" << report.frames << " frames, " << report.flipped
              << " flipped triangles)\n";
  return 0;
}

} // namespace retarget2d::cli
