#include "retarget2d/motion/bending_connections.h"

#include "retarget2d/mesh/face_locator.h"
#include "retarget2d/motion/node_bends.h"
#include "retarget2d/motion/part_motions.h"

#include <algorithm>
#include <cmath>

namespace retarget2d {
namespace {
constexpr double plateau = 0.02; // bends within 2 % of the peak read it
} // namespace

void add_bending_connections(CorrectedSkeleton& corrected, const std::vector<PartBorder>& borders,
                             const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F,
                             const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                             double turn, double span) {
  if (F.rows() == 0) return;
  Skeleton& s = corrected.skeleton;
  const FaceLocator locator(V0, F);
  // What each node bends: as read here where it can be, else its joint's turn.
  const Eigen::VectorXd read = node_bends(V0, F, frames, used, s, span);
  std::vector<double> bend(s.nodes.size(), 0);
  for (size_t n = 0; n < s.nodes.size(); ++n)
    bend[n] = std::isfinite(read(static_cast<Eigen::Index>(n))) ? read(static_cast<Eigen::Index>(n))
              : corrected.joint[n] >= 0 ? borders[static_cast<size_t>(corrected.joint[n])].turn
                                        : 0;
  std::vector<size_t> todo(s.bones.size());
  for (size_t i = 0; i < todo.size(); ++i) todo[i] = i;
  while (!todo.empty()) {
    const size_t bi = todo.back();
    todo.pop_back();
    const Skeleton::Bone& b = s.bones[bi];
    const Eigen::Index P = b.path.rows();
    if (P < 3) continue;
    const Skeleton::Node &nf = node(s, b.from), &nt = node(s, b.to);
    const Eigen::Vector2d pf(nf.x, nf.y), pt(nt.x, nt.y);
    Eigen::VectorXd arc(P), radius(P);
    std::vector<FaceLocator::Hit> hits(static_cast<size_t>(P));
    std::vector<int> free(static_cast<size_t>(P) + 1, 0); // prefix count of usable points
    for (Eigen::Index k = 0; k < P; ++k) {
      const Eigen::Vector2d p = b.path.row(k).transpose();
      arc(k) = k == 0 ? 0 : arc(k - 1) + (b.path.row(k) - b.path.row(k - 1)).norm();
      radius(k) = b.radius.size() == P && b.radius(k) > 0 ? b.radius(k) : 0.5 * (nf.radius + nt.radius);
      hits[static_cast<size_t>(k)] = locator.locate(p);
      // Half a radius clear of the bone's nodes (Euclidean: a node moved onto a joint hooks its path).
      const bool ok = hits[static_cast<size_t>(k)].face >= 0 && hits[static_cast<size_t>(k)].distance == 0 &&
                      (p - pf).norm() >= 0.5 * nf.radius && (p - pt).norm() >= 0.5 * nt.radius;
      free[static_cast<size_t>(k) + 1] = free[static_cast<size_t>(k)] + ok;
    }
    // Per used frame, prefix sums of the usable points' rigid sums.
    std::vector<std::vector<RigidSums>> prefix;
    for (size_t t = 0; t < frames.size(); ++t) {
      if (!used[t]) continue;
      std::vector<RigidSums> ps(static_cast<size_t>(P) + 1);
      for (size_t k = 0; k < static_cast<size_t>(P); ++k) {
        ps[k + 1] = ps[k];
        if (free[k + 1] > free[k]) ps[k + 1].add(locator.carried(hits[k], V0), locator.carried(hits[k], frames[t]));
      }
      prefix.push_back(std::move(ps));
    }
    if (prefix.empty()) continue;
    const auto index = [&](double a) {
      return static_cast<size_t>(std::lower_bound(arc.data(), arc.data() + P, a) - arc.data());
    };
    // The bend at every path point (0 where it cannot be read).
    Eigen::VectorXd degrees = Eigen::VectorXd::Zero(P);
    for (Eigen::Index k = 1; k + 1 < P; ++k) {
      const double r = radius(k);
      if (r <= 0 || free[static_cast<size_t>(k) + 1] == free[static_cast<size_t>(k)]) continue;
      // Each side: the usable points from half to `span` radii along the bone, spanning at least a radius.
      const size_t i0 = index(arc(k) - span * r), i1 = index(arc(k) - 0.5 * r);
      const size_t j0 = index(arc(k) + 0.5 * r), j1 = index(arc(k) + span * r);
      const auto spans = [&](size_t lo, size_t hi) {
        if (free[hi] - free[lo] < 2) return false;
        size_t first = lo, last = hi - 1;
        while (free[first + 1] == free[first]) ++first;
        while (free[last + 1] == free[last]) --last;
        return arc(static_cast<Eigen::Index>(last)) - arc(static_cast<Eigen::Index>(first)) >= r;
      };
      if (!spans(i0, i1) || !spans(j0, j1)) continue;
      double lo = 0, hi = 0;
      for (const auto& ps : prefix) {
        const double a = std::remainder((ps[j1] - ps[j0]).angle() - (ps[i1] - ps[i0]).angle(), 2 * M_PI);
        lo = std::min(lo, a), hi = std::max(hi, a);
      }
      degrees(k) = (hi - lo) * 180 / M_PI;
    }
    Eigen::Index peak = 0;
    const double best = degrees.maxCoeff(&peak);
    if (best < turn) continue;
    // A joint between the two sides reads the same from every point that keeps them apart: the middle of
    // the run of points reading the peak.
    Eigen::Index lo = peak, hi = peak;
    while (lo > 0 && degrees(lo - 1) >= (1 - plateau) * best) --lo;
    while (hi + 1 < P && degrees(hi + 1) >= (1 - plateau) * best) ++hi;
    const double middle = 0.5 * (arc(lo) + arc(hi));
    for (Eigen::Index k = lo; k <= hi; ++k)
      if (std::abs(arc(k) - middle) < std::abs(arc(peak) - middle)) peak = k;
    const Eigen::Vector2d q = b.path.row(peak).transpose();
    const double r = radius(peak);
    // Not a joint already there: a node within a radius, or one within `span` radii that bends as much.
    bool taken = false;
    for (size_t n = 0; n < s.nodes.size() && !taken; ++n) {
      const double d = (Eigen::Vector2d(s.nodes[n].x, s.nodes[n].y) - q).norm();
      taken = d < std::max(r, s.nodes[n].radius) || (d <= span * r && bend[n] >= best);
    }
    if (taken) continue;
    split_bone(s, bi, peak, q, r);
    corrected.joint.push_back(CorrectedSkeleton::bend);
    bend.push_back(best);
    todo.push_back(bi);
    todo.push_back(s.bones.size() - 1);
  }
}

} // namespace retarget2d
