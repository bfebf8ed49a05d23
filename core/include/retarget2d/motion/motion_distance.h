#pragma once
#include "retarget2d/io/sequence_io.h"

#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// The pairs of faces that share an edge, measured in the base pose.
struct FaceEdges {
  Eigen::MatrixX2i faces; // #E by 2 the two faces
  Eigen::MatrixX2i ends;  // #E by 2 the shared edge's two vertices
  Eigen::VectorXd geo;    // #E centroid to centroid through the shared edge's midpoint
  Eigen::VectorXd length; // #E the shared edge's length
};
FaceEdges face_edges(const Mesh& mesh);

struct MotionDistanceOptions {
  // A face counts in a frame only where its area ratio det F lies within [collapse, 1 / collapse]: a
  // flipped or collapsed triangle has no meaningful gradient there.
  double collapse = 0.1;
  // A frame in which faces that do not count cover more than this fraction of the area is one the 2D mesh
  // cannot follow (a cat rolled on its back): it is left out entirely.
  double fold = 0.15;
  // The statistic over frames: the mean of the largest ceil(top * frames) values. The maximum lets one
  // frame decide; the mean washes out joints that bend in only part of the cycle.
  double top = 0.125;
};

// Motion distance between adjacent faces (method eq. 2): for every face edge, the statistic over frames of
// ||F_i - F_j||^2 / geo(f_i, f_j). Frames are visited one at a time: memory is #E * ceil(top * frames)
// values, whatever the sequence's length.
struct MotionDistance {
  FaceEdges edges;
  Eigen::VectorXd D;            // #E
  std::vector<bool> frame_used; // per frame: false where the 2D mesh cannot follow it
  Eigen::VectorXd folded;       // per frame: area fraction of faces that do not count
};
MotionDistance motion_distance(const Sequence& sequence, const MotionDistanceOptions& options = {});

} // namespace retarget2d
