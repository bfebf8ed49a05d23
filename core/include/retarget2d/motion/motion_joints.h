#pragma once
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/motion/corrected_skeleton.h"
#include "retarget2d/motion/hinged_parts.h"
#include "retarget2d/motion/motion_distance.h"
#include "retarget2d/motion/part_borders.h"
#include "retarget2d/motion/rigid_parts.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"

#include <vector>

namespace retarget2d {

struct MotionJointsOptions {
  MotionDistanceOptions distance;
  RigidPartsOptions parts;
  HingedPartsOptions hinges;
  PartBordersOptions borders;
  double reach = 1.0; // corrected_skeleton: how far (in node radii) a node moves to a joint
  // drop_still_connections: a connection node bending less than this many degrees is no joint. Half the
  // borders' 10, to be safe: on the project's motions the tails' and legs' kinks read 0.9 to 2.7 and
  // joints the region merging left whole 9.5 to 21 (a tail turning 11 at its joint reads 11.4).
  double still = 5;
  SkeletonOptions skeleton;
};

// The reference stage (method 1.2): motion distance, near-rigid parts, joints at their borders, the
// base pose's skeleton corrected by them, and every node followed through every frame.
struct MotionJoints {
  MotionDistance distance;
  Eigen::VectorXi parts; // #F part per face
  std::vector<PartBorder> borders;
  Skeleton extracted; // the skeleton before correction
  CorrectedSkeleton corrected;
  std::vector<Eigen::MatrixX2d> tracks; // per frame, #nodes by 2 (corrected.skeleton's node order)
};

// `given`, when not null, replaces the skeleton extracted from the base pose (one placed by hand).
MotionJoints motion_joints(const Sequence& sequence, const MotionJointsOptions& options = {},
                           const Skeleton* given = nullptr);

} // namespace retarget2d
