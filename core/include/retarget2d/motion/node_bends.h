#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// How far the shape bends at each connection node over a motion: the range over the frames (the base
// pose's 0 included) of the rotation of the shape along one of the node's bones against the shape along
// the other. Each side is the bone's path from half to `span` times the node's radius from the node (and
// half a radius short of the bone's far node), its points carried by the faces under them and fitted
// rigidly per frame: points, not vertices, for a coarse mesh has only a few vertices along a limb. It tells
// a node at a joint the motion did not cut apart (a fetlock bending 14 degrees inside a lower-leg part)
// from a kink of the outline on a stiff limb.
//   V0        #V by 2 base positions
//   F         #F by 3 triangles
//   frames    per frame #V by 2 positions; used  per frame, whether the mesh can follow it
//   skeleton  the base pose's skeleton, in V0's coordinates
// Returns #nodes degrees (skeleton's node order); NaN where a node has not two bones, no radius, or a side
// has fewer than two points inside the mesh.
Eigen::VectorXd node_bends(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F,
                           const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                           const Skeleton& skeleton, double span = 3.0);

} // namespace retarget2d
