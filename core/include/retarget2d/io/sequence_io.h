#pragma once
#include "retarget2d/mesh/mesh.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace retarget2d {

// A SEQUENCE (see the interface): one mesh, its base pose, and its vertex positions in every frame.
struct Sequence {
  Mesh base;                            // base pose, with texture coordinates when base.obj has them
  std::vector<Eigen::MatrixX2d> frames; // #V by 2 per frame, in the frames' order
  std::vector<std::string> frame_files; // file name of each frame
};

// Reads a SEQUENCE directory: `base.obj` (or, without it, the first frame) as the base pose, the other
// *.obj files as frames in natural name order (frame_2 before frame_10). Throws InputError naming the
// first offending file when the folder is missing or holds fewer than two frames, a base triangle has zero
// area, a frame's vertex count or face list differs from the base's, or a coordinate is not finite.
Sequence read_sequence(const std::string& dir);

// Writes `base` as DIR/base.obj (with texture coordinates when it has them) and each frame as
// DIR/frame_0001.obj ... (same faces), coordinates to 1/1000 of a unit, each file atomically.
//   frames  #V by 2 positions per frame
void write_sequence(const std::string& dir, const Mesh& base, const std::vector<Eigen::MatrixX2d>& frames);

// True when `a` sorts before `b` with digit runs compared as numbers.
bool natural_less(const std::string& a, const std::string& b);

} // namespace retarget2d
