#include "retarget2d/transfer/reference_joints.h"

#include "retarget2d/matching/skeleton_graph.h"
#include "retarget2d/motion/corrected_skeleton.h"

#include <algorithm>

namespace retarget2d {

namespace {

// The nodes of a chain from `from` through nodes of degree two, leaving by `first`, to the first node
// flagged in `stop` (included); empty when the chain ends or forks before one.
std::vector<int> chain_to(const SkeletonGraph& g, int from, int first, const std::vector<bool>& stop) {
  std::vector<int> out{from, first};
  while (!stop[static_cast<size_t>(out.back())]) {
    const auto& next = g.next[static_cast<size_t>(out.back())];
    if (next.size() != 2) return {};
    const int on = next[0].to == out[out.size() - 2] ? next[1].to : next[0].to;
    if (std::find(out.begin(), out.end(), on) != out.end()) return {};
    out.push_back(on);
  }
  return out;
}

double chain_length(const SkeletonGraph& g, const std::vector<int>& chain) {
  double length = 0;
  for (size_t k = 1; k < chain.size(); ++k)
    for (const auto& link : g.next[static_cast<size_t>(chain[k - 1])])
      if (link.to == chain[k]) {
        length += link.length;
        break;
      }
  return length;
}

} // namespace

Skeleton with_reference_joints(const Skeleton& target, const Skeleton& reference, const std::vector<int>& joint,
                               const SkeletonMatch& match, std::vector<LegStem>& stems) {
  Skeleton out = target;
  const SkeletonGraph gr(reference);
  std::vector<int> partner(reference.nodes.size(), -1); // reference index -> target node id, unshared pairs
  std::vector<bool> matched(reference.nodes.size(), false);
  for (const auto& p : match.pairs) {
    if (p.shared || !gr.index.count(p.reference)) continue;
    const size_t r = static_cast<size_t>(gr.index.at(p.reference));
    partner[r] = p.target, matched[r] = true;
  }
  for (size_t r = 0; r < reference.nodes.size(); ++r) {
    if (r >= joint.size() || joint[r] == CorrectedSkeleton::none || matched[r] || gr.next[r].size() != 2) continue;
    const std::vector<int> up = chain_to(gr, static_cast<int>(r), gr.next[r][0].to, matched),
                           down = chain_to(gr, static_cast<int>(r), gr.next[r][1].to, matched);
    if (up.empty() || down.empty()) continue;
    const double a = chain_length(gr, up), b = chain_length(gr, down);
    if (a + b <= 0) continue;
    const double share = a / (a + b); // of the way from up's end to down's end
    // The target's chain between the two matched nodes.
    const SkeletonGraph gt(out);
    const int from = partner[static_cast<size_t>(up.back())], to = partner[static_cast<size_t>(down.back())];
    if (!gt.index.count(from) || !gt.index.count(to) || from == to) continue;
    std::vector<bool> goal(out.nodes.size(), false);
    goal[static_cast<size_t>(gt.index.at(to))] = true;
    const std::vector<int> path = gt.path_to(gt.index.at(from), goal);
    if (path.size() < 2 || path.back() != gt.index.at(to)) continue;
    bool simple = true;
    for (size_t k = 1; k + 1 < path.size(); ++k) simple = simple && gt.next[static_cast<size_t>(path[k])].size() == 2;
    if (!simple) continue;
    // The point at `share` of the target chain's length, on the bone it falls on.
    double left = share * chain_length(gt, path);
    for (size_t k = 1; k < path.size(); ++k) {
      const SkeletonGraph::Link* link = nullptr;
      for (const auto& l : gt.next[static_cast<size_t>(path[k - 1])])
        if (l.to == path[k]) link = &l;
      if (!link) break;
      if (left > link->length && k + 1 < path.size()) {
        left -= link->length;
        continue;
      }
      const Skeleton::Bone bone = out.bones[static_cast<size_t>(link->bone)];
      // The path point at `left` from the chain's side of the bone.
      const bool forward = gt.index.at(bone.from) == path[k - 1];
      const Eigen::Index m = bone.path.rows();
      Eigen::Index at = -1;
      double walked = 0;
      for (Eigen::Index i = 1; i < m && at < 0; ++i) {
        const Eigen::Index p = forward ? i : m - 1 - i, q = forward ? i - 1 : m - i;
        walked += (bone.path.row(p) - bone.path.row(q)).norm();
        if (walked >= left) at = p;
      }
      if (at <= 0 || at >= m - 1) break;
      const Eigen::Vector2d point = bone.path.row(at).transpose();
      const double r = bone.radius.size() == m ? bone.radius(at) : 0;
      bool near = false;
      for (const auto& n : out.nodes) near = near || (Eigen::Vector2d(n.x, n.y) - point).norm() < 2 * r;
      if (near || r <= 0) break;
      const int added = split_bone(out, static_cast<size_t>(link->bone), at, point, r);
      // A leg's first node below where a slit stem parts is now the new one.
      for (LegStem& stem : stems) { // `bone` is the split bone as it was
        const bool at_part = bone.from == stem.part || bone.to == stem.part;
        const int below = bone.from == stem.part ? bone.to : bone.from;
        if (at_part && stem.leg_a == below) stem.leg_a = added;
        if (at_part && stem.leg_b == below) stem.leg_b = added;
      }
      break;
    }
  }
  for (size_t k = 0; k < out.bones.size(); ++k) out.bones[k].id = static_cast<int>(k);
  return out;
}

} // namespace retarget2d
