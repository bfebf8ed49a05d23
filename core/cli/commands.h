#pragma once
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/motion.h"
#include "retarget2d/transfer/retargeter.h"

#include <string>

// One function per sub-command: the argument parser (main.cpp) fills the options and calls it. Each
// returns the exit code and throws InputError for bad input.
namespace retarget2d::cli {

struct MeshArgs {
  std::string image, output, overlay;
  int triangles = 500;
  double min_angle = 20.7;
  bool json = false;
};
int mesh_command(const MeshArgs& args);

struct SkeletonArgs {
  std::string input, output, overlay, image;
  int corners = SkeletonOptions{}.corners;
  bool json = false;
};
int skeleton_command(const SkeletonArgs& args);

struct DrawArgs {
  std::string animal, output;
  unsigned seed = 0;
  int width = 1000;
};
int draw_command(const DrawArgs& args);

struct CastArgs {
  std::string output;
  unsigned seeds = 1;
  bool skeletons = false;
};
int cast_command(const CastArgs& args);

struct MotionArgs {
  std::string animal, gait, output, sheet;
  MotionOptions options;
};
int motion_command(const MotionArgs& args);

struct JointsArgs {
  std::string sequence, output, overlay, skeleton;
  bool json = false;
};
int joints_command(const JointsArgs& args);

struct MatchArgs {
  std::string reference, target, output, overlay, pairs, matcher = "default";
  double eta = 0.5, gamma = 0.5;
  bool json = false;
};
int match_command(const MatchArgs& args);

struct RunArgs {
  std::string reference, target, output, pairs, beta = "one", transfer = "rotations", matcher = "default";
  std::string formats = "obj,png,mp4";
  int triangles = 2000;
  double root_scale = 0, eta = 0.5, gamma = 0.5;
  double carry_gradients = RetargetOptions{}.carry_gradients;
  bool json = false;
};
int run_command(const RunArgs& args);

} // namespace retarget2d::cli
