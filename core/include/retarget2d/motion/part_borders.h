#pragma once
#include "retarget2d/motion/motion_distance.h"
#include "retarget2d/motion/part_motions.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Where two near-rigid parts meet: one connected run of face edges between them.
struct PartBorder {
  int a = 0, b = 0;                                 // the two parts, a < b
  Eigen::Vector2d middle = Eigen::Vector2d::Zero(); // its edges' midpoints, weighted by length
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the joint: the hinge, or the middle where it has none
  double length = 0;                                // along its edges
  double thickness = 0; // the shape's thickness at the middle (twice the distance to the outline)
  double turn = 0;      // the range of one part's rotation against the other's over the motion, degrees
  double slip = 0;      // RMS distance the hinge point moves apart on the two parts
  bool joint = false;
  std::vector<Eigen::Index> edges; // its rows of the face graph
  Eigen::MatrixX4d segments;       // #edges by 4 each edge's two ends in the base pose, x0 y0 x1 y1
};

struct PartBordersOptions {
  // A joint turns by at least this many degrees over the motion, about a hinge within `reach` thicknesses
  // of the border's middle, and either
  double turn = 10;
  double reach = 1.5;
  // ... cuts across a limb: a border at most `seam` thicknesses long, whose hinge stays put on both parts
  // within `loose` thicknesses (RMS; real meshes bend within a part);
  double seam = 2.0;
  double loose = 0.75;
  // ... or, however long the border, has a hinge that stays put within `slip` thicknesses: a near leg
  // drawn over the body turns about the shoulder inside it. Parts that slide over each other, or a strip
  // that folds between them, have neither.
  double slip = 0.15;
  // A border longer than `seam` thicknesses is a joint only where its parts turn by this many degrees: on
  // the project's motions the long borders that turned 11 to 12 degrees lay along the trunk away from any
  // joint, those at shoulders and stifles turned 20 to 26.
  double seam_turn = 15;
};

// The borders between parts, each with the hinge of the two parts' relative motion: the point p that
// minimises sum_t |M_a,t(p) - M_b,t(p)|^2 over the frames' rigid motions M, a 2 by 2 least-squares problem
// that is well posed as soon as the parts turn against each other.
//   mesh     the base pose
//   edges    its face graph
//   parts    #F part per face
//   motions  part_motions of the frames used
std::vector<PartBorder> part_borders(const Mesh& mesh, const FaceEdges& edges, const Eigen::VectorXi& parts,
                                     const std::vector<std::vector<Rigid2>>& motions,
                                     const PartBordersOptions& options = {});

} // namespace retarget2d
