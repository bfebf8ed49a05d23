#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/joints_json.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/render/parts_overlay.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace retarget2d::cli {

int joints_command(const JointsArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  check_writable(args.output);
  if (!args.overlay.empty()) check_writable(args.overlay);
  const Sequence sequence = read_sequence(args.sequence);
  Skeleton given;
  if (!args.skeleton.empty()) given = read_skeleton(args.skeleton);
  MotionJoints m;
  try {
    m = motion_joints(sequence, {}, args.skeleton.empty() ? nullptr : &given);
  } catch (const InputError& e) {
    rethrow_with_file(args.sequence, e);
  }
  write_joints(m, args.output);
  if (!args.overlay.empty())
    write_image(parts_overlay(sequence.base, m.parts, m.borders, m.corrected.skeleton), args.overlay);
  if (args.json) {
    int joints = 0, used = 0;
    for (const auto& b : m.borders) joints += b.joint;
    for (const bool u : m.distance.frame_used) used += u;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << nlohmann::json{{"sequence", args.sequence},
                                {"output", args.output},
                                {"frames", sequence.frames.size()},
                                {"frames_used", used},
                                {"segments", m.parts.maxCoeff() + 1},
                                {"joints", joints},
                                {"nodes", m.corrected.skeleton.nodes.size()},
                                {"seconds", seconds}}
                     .dump()
              << "\n";
  }
  return 0;
}

} // namespace retarget2d::cli
