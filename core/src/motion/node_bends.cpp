#include "retarget2d/motion/node_bends.h"

#include "retarget2d/mesh/face_locator.h"
#include "retarget2d/motion/part_motions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace retarget2d {

Eigen::VectorXd node_bends(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F,
                           const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                           const Skeleton& skeleton, double span) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd out = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(skeleton.nodes.size()), nan);
  if (F.rows() == 0) return out;
  const FaceLocator locator(V0, F);
  for (size_t n = 0; n < skeleton.nodes.size(); ++n) {
    const Skeleton::Node& node = skeleton.nodes[n];
    const std::vector<int> two = bones_at(skeleton, node.id);
    if (two.size() != 2 || node.radius <= 0) continue;
    // Each side: its path points from half to `span` radii along the bone, up to half a radius short of
    // the bone's far node (the shape past it bends at that node), each carried by the face under it.
    std::vector<FaceLocator::Hit> sides[2];
    for (int side = 0; side < 2; ++side) {
      const Skeleton::Bone& b = skeleton.bones[static_cast<size_t>(two[static_cast<size_t>(side)])];
      const bool forward = b.from == node.id;
      const Skeleton::Node& far = retarget2d::node(skeleton, forward ? b.to : b.from);
      const double end =
          std::min(span * node.radius, bone_length(b) - 0.5 * (far.radius > 0 ? far.radius : node.radius));
      double arc = 0;
      for (Eigen::Index k = 1; k < b.path.rows() && arc <= end; ++k) {
        const Eigen::Index i = forward ? k : b.path.rows() - 1 - k, prev = forward ? k - 1 : i + 1;
        arc += (b.path.row(i) - b.path.row(prev)).norm();
        if (arc < 0.5 * node.radius || arc > end) continue;
        const FaceLocator::Hit hit = locator.locate(b.path.row(i).transpose());
        if (hit.face >= 0 && hit.distance == 0) sides[side].push_back(hit);
      }
    }
    if (sides[0].size() < 2 || sides[1].size() < 2) continue;
    std::vector<Eigen::Vector2d> rest[2];
    for (int side = 0; side < 2; ++side)
      for (const auto& h : sides[side]) rest[side].push_back(locator.carried(h, V0));
    double lo = 0, hi = 0;
    for (size_t t = 0; t < frames.size(); ++t) {
      if (!used[t]) continue;
      RigidSums s[2];
      for (int side = 0; side < 2; ++side)
        for (size_t i = 0; i < sides[side].size(); ++i)
          s[side].add(rest[side][i], locator.carried(sides[side][i], frames[t]));
      const double a = std::remainder(s[1].angle() - s[0].angle(), 2 * M_PI);
      lo = std::min(lo, a), hi = std::max(hi, a);
    }
    out(static_cast<Eigen::Index>(n)) = (hi - lo) * 180 / M_PI;
  }
  return out;
}

} // namespace retarget2d
