#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

struct HingedPartsOptions {
  // A part is cut in two across a bone where two rigid motions leave at most 1 - gain of one rigid
  // motion's squared residual over the frames ...
  double gain = 0.45;
  // ... and the two halves' relative rotation ranges over at least this many degrees (a limb bending, not
  // a trunk squashed or a blend between parts).
  double turn = 10;
  // Each half covers at least this fraction of the mesh's area (rigid_parts' smallest part) and `piece`
  // times the squared radius of the bone at the cut (a limb's width by half a radius along it): a cut
  // through a small blob where limbs meet is no hinge.
  double min_area = 0.005;
  double piece = 1.0;
};

// Region merging keeps together what bends little next to the body: a shoulder blade and its upper arm
// turn 14 to 24 degrees against each other where knees and hocks turn 40 to 60, and the body's blended
// faces in the same part spread its motion distance as much as the bend does. So each part that holds a
// junction node is tried cut across every bone inside it (the line through a path point, normal to the
// bone), and the best cut is kept when its halves pass `gain` and `turn`; once per part. Measured on the
// project's motions: 84 instead of 81 of the 90 bending joints. Tried on every part: 85, but Sumner's
// horse gallop went from 21 to 28 parts (its pasterns and tail cut again). Cutting the halves again: the
// band of a shoulder blade cut twice near the withers, spurious nodes, and the panther's gallop onto
// itself over 1 %.
//   V0        #V by 2 base positions
//   F         #F by 3 triangles
//   parts     #F part per face (rigid_parts)
//   frames    per frame #V by 2 positions; used  per frame, whether the mesh can follow it
//   skeleton  the base pose's skeleton, in V0's coordinates
// Returns #F part ids: the old ids, each cut part's second half numbered after them.
Eigen::VectorXi hinged_parts(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& parts,
                             const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                             const Skeleton& skeleton, const HingedPartsOptions& options = {});

} // namespace retarget2d
