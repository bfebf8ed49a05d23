#pragma once
#include "retarget2d/motion/corrected_skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Adds a connection node where the shape bends along a bone between its nodes: a joint the parts left
// whole (a camel's neck bending smoothly inside one part, a fetlock inside a lower-leg part that holds no
// junction). At every path point the shape along the bone before it and after it (the path points from
// half to `span` radii away, each side spanning at least a radius, half a node's radius clear of the
// bone's nodes) is fitted rigidly per frame, as node_bends reads a node; where the range of the two
// sides' relative angle peaks at `turn` degrees or more, a node goes in the middle of the points reading
// the peak, unless a node lies within a radius of it or one within `span` radii bends as much (that
// node's joint, read again). Each half is read again. The nodes are marked CorrectedSkeleton::bend.
// Measured on the project's motions: 86 instead of 84 of the 90 bending joints, no limb more crowded.
//   borders  those corrected_skeleton used (a joint node's bend is its border's turn where node_bends
//            cannot read it)
//   V0       #V by 2 base positions
//   F        #F by 3 triangles
//   frames   per frame #V by 2 positions; used  per frame, whether the mesh can follow it
void add_bending_connections(CorrectedSkeleton& corrected, const std::vector<PartBorder>& borders,
                             const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F,
                             const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                             double turn = 10, double span = 3);

} // namespace retarget2d
