#pragma once
#include "retarget2d/motion/motion_distance.h"

#include <Eigen/Core>

namespace retarget2d {

struct RigidPartsOptions {
  // Felzenszwalb-Huttenlocher's constant: a part C takes an edge of weight D across its border while
  // D <= Int(C) + k * median(D) / area(C), with area(C) a fraction of the mesh's area and Int(C) the
  // heaviest edge inside C. Relative to D's own distribution and to the area: no per-sequence tuning.
  double k = 0.07;
  // Parts smaller than this fraction of the mesh's area join the neighbour they share the longest
  // border with.
  double min_area = 0.005;
};

// Near-rigid parts of a reference mesh by region merging on its face graph, D as the edge weight.
//   area   #F face areas in the base pose
//   edges  the face graph (face_edges)
//   D      #E motion distance per edge
// Returns #F part ids, 0 .. P-1, numbered by decreasing area.
Eigen::VectorXi rigid_parts(const Eigen::VectorXd& area, const FaceEdges& edges, const Eigen::VectorXd& D,
                            const RigidPartsOptions& options = {});

} // namespace retarget2d
