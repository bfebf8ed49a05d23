#pragma once
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/synth/motion.h"
#include "retarget2d/transfer/retargeter.h"

#include <Eigen/Core>
#include <string>
#include <vector>

// Measures of a retargeted motion against a ground truth, shared by the transfer tests and the transfer
// table (README).
namespace retarget2d::test {

// A project motion as a SEQUENCE (its mesh and frames).
Sequence sequence_of(const Motion& motion);

// The ground truth carried onto another mesh of the same drawing: each vertex of V0 placed by its
// barycentric coordinates in the truth's base mesh, in every frame.
//   V0  #V by 2 base positions of the mesh to compare;  truth  base mesh and frames
std::vector<Eigen::MatrixX2d> carried_truth(const Eigen::MatrixX2d& V0, const Sequence& truth);

// Intersection over union of two meshes' silhouettes, rasterised at 1 pixel.
double silhouette_iou(const Eigen::MatrixX2d& Va, const Eigen::MatrixX3i& Fa, const Eigen::MatrixX2d& Vb,
                      const Eigen::MatrixX3i& Fb);

// A retargeted motion scored against the target's own ground-truth motion (same drawing, same gait), when
// there is one (error and IoU stay 0 without).
struct TransferScore {
  int frames = 0, flipped = 0;
  double error = 0;      // mean vertex distance to the carried truth, fraction of the target's height
  double iou = 0;        // mean silhouette IoU against the truth
  double static_iou = 0; // the same for the target standing still in its base pose
  double feet_phase = 0; // mean correlation of matched feet's horizontal motion (target vs reference)
  double feet_swing = 0; // mean ratio of their horizontal ranges, target over reference, in body sizes
  double feet_error = 0; // mean distance of the matched feet from the truth's, fraction of the height
  int feet = 0;          // matched feet it was measured on
};
TransferScore score_transfer(const Retargeter& retargeter, const Sequence* truth);

} // namespace retarget2d::test
