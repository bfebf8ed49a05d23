#include "retarget2d/motion/motion_joints.h"

#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "retarget2d/motion/bending_connections.h"
#include "retarget2d/motion/hinged_parts.h"
#include "retarget2d/motion/node_bends.h"
#include "retarget2d/motion/part_motions.h"
#include "retarget2d/motion/skeleton_tracks.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace retarget2d {

MotionJoints motion_joints(const Sequence& sequence, const MotionJointsOptions& o, const Skeleton* given) {
  MotionJoints out;
  out.distance = motion_distance(sequence, o.distance);
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(sequence.base, V0, F);
  if (given) {
    out.extracted = *given;
  } else {
    // A mesh whose near legs are cut free of the body along their outline (as the project's own motions
    // are) rasterises with slits; 1 % of the size closes them.
    const cv::Mat silhouette = mesh_mask(sequence.base);
    const cv::Rect box = cv::boundingRect(silhouette);
    const cv::Mat mask = close_slits(silhouette, static_cast<int>(0.01 * std::max(box.width, box.height)) + 1);
    // Read as a drawing's alpha is, by the faces' coverage of each pixel, the slits and the pixels beside
    // them filled (a slit's own partial coverage would cut the leg off again). Measured against the
    // mask alone: 80 instead of 77 of the 94 ground-truth joints, self-transfer 0.0 to 0.13 % lower.
    cv::Mat coverage = mesh_coverage(sequence.base), near;
    cv::dilate(mask & ~silhouette, near, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    coverage.setTo(255, near & mask);
    out.extracted = skeleton_from_mask(coverage, o.skeleton);
  }
  const Eigen::VectorXd face_area = signed_areas(V0, F).cwiseAbs();
  out.parts = rigid_parts(face_area, out.distance.edges, out.distance.D, o.parts);
  out.parts = hinged_parts(V0, F, out.parts, sequence.frames, out.distance.frame_used, out.extracted, o.hinges);
  // Every part's rigid motion in every frame: the hinges use the frames the mesh can follow, the tracks
  // every frame.
  const auto members = part_vertices(F, out.parts, V0.rows());
  std::vector<std::vector<Rigid2>> motions, followed;
  for (size_t t = 0; t < sequence.frames.size(); ++t) {
    motions.push_back(part_motions(V0, members, sequence.frames[t]));
    if (out.distance.frame_used[t]) followed.push_back(motions.back());
  }
  out.borders = part_borders(sequence.base, out.distance.edges, out.parts, followed, o.borders);
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(out.parts.maxCoeff() + 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f) areas(out.parts(f)) += face_area(f);
  out.corrected = corrected_skeleton(out.extracted, out.borders, areas, o.reach);
  drop_still_connections(out.corrected, out.borders,
                         node_bends(V0, F, sequence.frames, out.distance.frame_used, out.corrected.skeleton),
                         o.still);
  add_bending_connections(out.corrected, out.borders, V0, F, sequence.frames, out.distance.frame_used,
                          o.borders.turn);
  out.tracks = skeleton_tracks(sequence.base, out.parts, motions, out.borders, out.corrected);
  return out;
}

} // namespace retarget2d
