#pragma once
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/motion/corrected_skeleton.h"
#include "retarget2d/motion/part_motions.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Every node of a corrected skeleton through every frame, by the rigid motion of the part it lies in; a
// node on a joint between two parts takes the mean of both parts' motions. One embedded mesh point is not
// enough: on a single-layer 2D mesh it follows whatever surface it lies on (a hip point on the near thigh
// moves down with the leg while the body rises).
// Returns, per frame, #nodes by 2 positions in the skeleton's node order.
//   motions  part_motions of every frame
std::vector<Eigen::MatrixX2d> skeleton_tracks(const Mesh& base, const Eigen::VectorXi& parts,
                                              const std::vector<std::vector<Rigid2>>& motions,
                                              const std::vector<PartBorder>& borders,
                                              const CorrectedSkeleton& skeleton);

} // namespace retarget2d
