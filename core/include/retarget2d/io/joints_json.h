#pragma once
#include "retarget2d/motion/motion_joints.h"

#include <string>

namespace retarget2d {

// `retarget2d.joints/1` text (see the interface): `segments` (the near-rigid parts, each with its faces),
// `joints` (x, y, the two segments, and here also length and thickness of the border), `seams` (borders
// too long to be joints, same fields), `skeleton` (the corrected skeleton), and `frames`: every node of it
// in every frame ([[x, y] per node] per frame, in the skeleton's node order), with `frame_used` (false
// where the 2D mesh cannot follow the frame).
std::string joints_to_json(const MotionJoints& joints);

// Writes joints_to_json atomically.
void write_joints(const MotionJoints& joints, const std::string& path);

} // namespace retarget2d
