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

namespace retarget2d::cli {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

int run_command(const RunArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  RetargetOptions options;
  options.beta = beta_from_string(args.beta, "--beta");
  options.root_scale = args.root_scale;
  options.carry_gradients = args.carry_gradients;
  options.matcher = args.matcher;
  options.match.eta = args.eta, options.match.gamma = args.gamma;
  RunExport exports = run_export_formats(args.formats, "--formats");
  options.transfer = transfer_from_string(args.transfer, "--transfer");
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
