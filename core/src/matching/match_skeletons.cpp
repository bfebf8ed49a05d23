#include "retarget2d/matching/match_skeletons.h"

#include "retarget2d/error.h"
#include "retarget2d/matching/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

namespace retarget2d {
namespace {

// One skeleton as the default matcher reads it.
struct Tree : SkeletonGraph {
  const Skeleton& s;
  explicit Tree(const Skeleton& sk) : SkeletonGraph(sk), s(sk) {}
  // Directions in which the bones leave node n, as angles in the body frame (along, across), degrees.
  std::vector<double> leaving(int n, const BodyPlan& plan) const {
    const auto& node = s.nodes[static_cast<size_t>(n)];
    const Eigen::Vector2d u = (plan.front - plan.hind).norm() > 1e-9
                                  ? Eigen::Vector2d((plan.front - plan.hind).normalized())
                                  : Eigen::Vector2d::UnitX();
    std::vector<double> out;
    for (const Link& l : next[static_cast<size_t>(n)]) {
      const auto& path = s.bones[static_cast<size_t>(l.bone)].path;
      const bool forward = s.bones[static_cast<size_t>(l.bone)].from == node.id;
      const Eigen::Index k = std::min<Eigen::Index>(path.rows() - 1, std::max<Eigen::Index>(1, path.rows() / 4));
      const Eigen::Vector2d d =
          path.row(forward ? k : path.rows() - 1 - k).transpose() - Eigen::Vector2d(node.x, node.y);
      out.push_back(std::atan2(d.dot(plan.down), d.dot(u)) * 180 / M_PI);
    }
    return out;
  }
  double length_sum(int n) const {
    double sum = 0;
    for (const Link& l : next[static_cast<size_t>(n)]) sum += l.length;
    return longest > 0 ? sum / longest : 0;
  }
};

} // namespace

SkeletonMatch match_skeletons(const Skeleton& reference, const Skeleton& target, const MatchOptions& o) {
  SkeletonMatch out;
  out.reference_plan = body_plan(reference);
  out.target_plan = body_plan(target);
  const BodyPlan &P = out.reference_plan, &Q = out.target_plan;
  const Tree A(reference), B(target);
  const size_t na = reference.nodes.size(), nb = target.nodes.size();
  std::vector<int> partner(na, -1);
  std::vector<bool> taken(nb, false);
  auto add = [&](int r, int t) {
    if (r < 0 || t < 0 || partner[static_cast<size_t>(r)] >= 0 || taken[static_cast<size_t>(t)]) return false;
    partner[static_cast<size_t>(r)] = t, taken[static_cast<size_t>(t)] = true;
    return true;
  };

  // By hand first.
  for (const auto& [r, t] : o.fixed) {
    if (!A.index.count(r)) throw InputError("pairs: the reference has no node " + std::to_string(r));
    if (!B.index.count(t)) throw InputError("pairs: the target has no node " + std::to_string(t));
    add(A.index.at(r), B.index.at(t));
  }

  // Tips, role to role; feet in order along the trunk, or each to the nearest along it when the counts differ.
  add(P.head_tip, Q.head_tip);
  add(P.tail_tip, Q.tail_tip);
  auto feet = [&](const std::vector<int>& x, const std::vector<int>& y) {
    if (x.size() == y.size()) {
      for (size_t k = 0; k < x.size(); ++k) add(x[k], y[k]);
      return;
    }
    const auto& few = x.size() < y.size() ? x : y;
    const auto& many = x.size() < y.size() ? y : x;
    const BodyPlan& pf = x.size() < y.size() ? P : Q;
    const BodyPlan& pm = x.size() < y.size() ? Q : P;
    for (const int f : few) {
      int best = -1;
      for (const int m : many)
        if (best < 0 || std::abs(pm.frame(m, 0) - pf.frame(f, 0)) < std::abs(pm.frame(best, 0) - pf.frame(f, 0))) {
          const bool free = x.size() < y.size() ? !taken[static_cast<size_t>(m)] : partner[static_cast<size_t>(m)] < 0;
          if (free) best = m;
        }
      if (best >= 0) x.size() < y.size() ? add(f, best) : add(best, f);
    }
  };
  feet(P.front_feet, Q.front_feet);
  feet(P.hind_feet, Q.hind_feet);
  add(P.trunk.front(), Q.trunk.front());
  add(P.trunk.back(), Q.trunk.back());

  // Along each matched limb, from its tip to the trunk, nodes by normalised length.
  std::vector<bool> trunk_a(na, false), trunk_b(nb, false);
  for (const int t : P.trunk) trunk_a[static_cast<size_t>(t)] = true;
  for (const int t : Q.trunk) trunk_b[static_cast<size_t>(t)] = true;
  auto positions = [](const Tree& T, const std::vector<int>& path) {
    std::vector<double> at(path.size(), 0.0);
    for (size_t k = 1; k < path.size(); ++k)
      for (const auto& l : T.next[static_cast<size_t>(path[k - 1])])
        if (l.to == path[k]) {
          at[k] = at[k - 1] + l.length;
          break;
        }
    for (double& x : at) x /= std::max(at.back(), 1e-12);
    return at;
  };
  // The inner nodes of two chains paired junction to junction first (by their share of the whole chain),
  // then the rest closest first by their share of the way between the paired nodes on either side (the
  // tip, the junctions, the chain's far end), in order along both and within `tolerance`. From the tip
  // down, the first node took the nearest free one: a fetlock took the only node of a leg that has no
  // fetlock, its hock, and the hock was left to the junction. By shares of the whole chain, the horse
  // (whose hind legs part low, at the hock) paired its hock with its own drawing's fetlock and its fetlock
  // with the node below.
  auto along_chains = [&](const std::vector<int>& x, const std::vector<int>& y, double tolerance) {
    const std::vector<double> px = positions(A, x), py = positions(B, y);
    const auto junction = [](const Tree& T, int n) { return T.next[static_cast<size_t>(n)].size() >= 3; };
    std::vector<std::pair<size_t, size_t>> paired; // with the chains' nodes already paired to each other
    for (size_t i = 0; i < x.size(); ++i)
      for (size_t j = 0; j < y.size(); ++j)
        if (partner[static_cast<size_t>(x[i])] == y[j]) paired.emplace_back(i, j);
    auto in_order = [&](size_t i, size_t j) {
      for (const auto& [a, b] : paired)
        if ((a < i) != (b < j) || (a == i) != (b == j)) return false;
      return true;
    };
    // `d(i, j)`: how far apart two inner nodes lie along their chains; infinite across a pair.
    auto pass = [&](bool junctions, const std::function<double(size_t, size_t)>& d) {
      std::vector<std::tuple<double, size_t, size_t>> close;
      for (size_t i = 1; i + 1 < x.size(); ++i)
        for (size_t j = 1; j + 1 < y.size(); ++j)
          if ((!junctions || (junction(A, x[i]) && junction(B, y[j]))) && d(i, j) <= tolerance)
            close.emplace_back(d(i, j), i, j);
      std::sort(close.begin(), close.end());
      for (const auto& [e, i, j] : close) {
        if (taken[static_cast<size_t>(y[j])] || partner[static_cast<size_t>(x[i])] >= 0 || !in_order(i, j)) continue;
        if (add(x[i], y[j])) paired.emplace_back(i, j);
      }
    };
    pass(true, [&](size_t i, size_t j) { return std::abs(py[j] - px[i]); });
    auto anchors = paired;
    anchors.emplace_back(0, 0), anchors.emplace_back(x.size() - 1, y.size() - 1);
    std::sort(anchors.begin(), anchors.end());
    const double far = std::numeric_limits<double>::infinity();
    pass(false, [&](size_t i, size_t j) {
      for (size_t k = 1; k < anchors.size(); ++k) {
        const auto [a0, b0] = anchors[k - 1];
        const auto [a1, b1] = anchors[k];
        if (a0 >= i || i >= a1) continue;
        if (b0 >= j || j >= b1) return far;
        const double sx = (px[i] - px[a0]) / std::max(px[a1] - px[a0], 1e-12);
        const double sy = (py[j] - py[b0]) / std::max(py[b1] - py[b0], 1e-12);
        return std::abs(sx - sy);
      }
      return far;
    });
  };
  const std::vector<std::pair<int, int>> tips = [&] {
    std::vector<std::pair<int, int>> v;
    for (size_t r = 0; r < na; ++r)
      if (partner[r] >= 0 && A.next[r].size() == 1) v.emplace_back(static_cast<int>(r), partner[r]);
    return v;
  }();
  for (const auto& [r, t] : tips) along_chains(A.path_to(r, trunk_a), B.path_to(t, trunk_b), 0.3);
  along_chains(P.trunk, Q.trunk, 0.2);

  // A reference foot left over where the target shows fewer feet at that end (two legs drawn one over the
  // other) goes with the target's foot nearest it along the trunk, as a shared pair: the hidden leg is behind
  // it. Before what is left is paired by position, which gave such a foot the other leg's knee.
  std::vector<bool> shared(na, false);
  for (const auto& [x, y] :
       {std::make_pair(&P.front_feet, &Q.front_feet), std::make_pair(&P.hind_feet, &Q.hind_feet)}) {
    if (x->size() <= y->size()) continue;
    for (const int f : *x) {
      if (partner[static_cast<size_t>(f)] >= 0) continue;
      int best = -1;
      for (const int g : *y)
        if (taken[static_cast<size_t>(g)] &&
            (best < 0 || std::abs(Q.frame(g, 0) - P.frame(f, 0)) < std::abs(Q.frame(best, 0) - P.frame(f, 0))))
          best = g;
      if (best >= 0) partner[static_cast<size_t>(f)] = best, shared[static_cast<size_t>(f)] = true;
    }
  }

  // What is left, within its role, nearest in the body frame.
  struct Candidate {
    double d;
    int r, t;
  };
  std::vector<Candidate> rest;
  for (size_t r = 0; r < na; ++r) {
    if (partner[r] >= 0) continue;
    for (size_t t = 0; t < nb; ++t) {
      if (taken[t] || P.role[r] != Q.role[t]) continue;
      const double d = (P.frame.row(static_cast<Eigen::Index>(r)) - Q.frame.row(static_cast<Eigen::Index>(t))).norm();
      if (d <= 0.25) rest.push_back({d, static_cast<int>(r), static_cast<int>(t)});
    }
  }
  std::sort(rest.begin(), rest.end(), [](const Candidate& x, const Candidate& y) { return x.d < y.d; });
  for (const auto& c : rest) add(c.r, c.t);

  // Reference nodes the target has no node for (a heel beside the toe, a fetlock node where the target's
  // leg has none) go with the nearest matched node of their own limb: the reference side of the paper's
  // followers.
  {
    std::vector<bool> matched(na, false);
    for (size_t r = 0; r < na; ++r) matched[r] = partner[r] >= 0;
    for (size_t r = 0; r < na; ++r) {
      if (matched[r] || P.role[r] == Role::Other || P.role[r] == Role::Trunk) continue;
      const std::vector<int> path = A.path_to(static_cast<int>(r), matched);
      const int m = path.back();
      if (path.size() > 1 && matched[static_cast<size_t>(m)] && P.role[static_cast<size_t>(m)] == P.role[r])
        partner[r] = partner[static_cast<size_t>(m)], shared[r] = true;
    }
  }
  // Scores and confidence of every pair.
  const double plans = 0.5 + 0.5 * std::min(P.confidence, Q.confidence);
  for (size_t r = 0; r < na; ++r) {
    const int t = partner[r];
    if (t < 0) continue;
    NodePair p;
    p.reference = reference.nodes[r].id, p.target = target.nodes[static_cast<size_t>(t)].id;
    p.shared = shared[r];
    p.step1 = 1 + 4 * angles_agreeing(A.leaving(static_cast<int>(r), P), B.leaving(t, Q), 50);
    p.step2 = 1 + 4 * std::exp(-3 * std::abs(A.length_sum(static_cast<int>(r)) - B.length_sum(t)));
    p.score = o.eta * p.step1 + o.gamma * p.step2;
    // Confidence: how well the two nodes agree by the paper's own cues (measured: the angle cue ranks right
    // pairs above wrong ones; positions in the body frames do not), scaled down where either plan is unsure.
    p.confidence = (p.step1 + p.step2) / 10 * plans;
    out.pairs.push_back(p);
    out.confidence += p.confidence;
    out.measure_c += p.score;
  }
  if (!out.pairs.empty()) out.confidence /= static_cast<double>(out.pairs.size());
  out.measure_c /= 5.0 * std::max<size_t>(1, na);

  // Unmatched target nodes follow the nearest matched node joined to them (paper 2.4).
  std::vector<bool> matched(nb, false);
  for (size_t t = 0; t < nb; ++t) matched[t] = taken[t];
  for (size_t t = 0; t < nb; ++t) {
    if (matched[t]) continue;
    const std::vector<int> path = B.path_to(static_cast<int>(t), matched);
    if (path.size() > 1)
      out.followers.emplace_back(target.nodes[t].id, target.nodes[static_cast<size_t>(path.back())].id);
  }
  return out;
}

} // namespace retarget2d
