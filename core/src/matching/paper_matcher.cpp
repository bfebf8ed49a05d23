#include "retarget2d/matching/paper_matcher.h"

#include "retarget2d/error.h"
#include "retarget2d/matching/skeleton_graph.h"
#include "retarget2d/skeleton/node_labels.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace retarget2d {
namespace {

constexpr double kMinD = 50; // degrees: two leaving angles agree below this (Algorithm 1)

// Maximum-weight one-to-one assignment of rows to columns (Hungarian method on costs -w), for the small
// groups of one label. Returns the column of each row, -1 where none.
std::vector<int> assign(const Eigen::MatrixXd& w) {
  const int n = static_cast<int>(w.rows()), m = static_cast<int>(w.cols()), k = std::max(n, m);
  if (n == 0 || m == 0) return std::vector<int>(static_cast<size_t>(n), -1);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(k, k);
  const double top = w.maxCoeff();
  c.topLeftCorner(n, m) = (top - w.array()).matrix();
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j)
      if (i >= n || j >= m) c(i, j) = top + 1; // dummy rows and columns
  // Potentials u, v and the matching p (columns to rows), 1-based as in the classic formulation.
  std::vector<double> u(static_cast<size_t>(k) + 1, 0), v(static_cast<size_t>(k) + 1, 0);
  std::vector<int> p(static_cast<size_t>(k) + 1, 0), way(static_cast<size_t>(k) + 1, 0);
  for (int i = 1; i <= k; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<size_t>(k) + 1, std::numeric_limits<double>::infinity());
    std::vector<bool> used(static_cast<size_t>(k) + 1, false);
    do {
      used[static_cast<size_t>(j0)] = true;
      const int i0 = p[static_cast<size_t>(j0)];
      double delta = std::numeric_limits<double>::infinity();
      int j1 = 0;
      for (int j = 1; j <= k; ++j) {
        if (used[static_cast<size_t>(j)]) continue;
        const double cur = c(i0 - 1, j - 1) - u[static_cast<size_t>(i0)] - v[static_cast<size_t>(j)];
        if (cur < minv[static_cast<size_t>(j)]) minv[static_cast<size_t>(j)] = cur, way[static_cast<size_t>(j)] = j0;
        if (minv[static_cast<size_t>(j)] < delta) delta = minv[static_cast<size_t>(j)], j1 = j;
      }
      for (int j = 0; j <= k; ++j)
        if (used[static_cast<size_t>(j)])
          u[static_cast<size_t>(p[static_cast<size_t>(j)])] += delta, v[static_cast<size_t>(j)] -= delta;
        else
          minv[static_cast<size_t>(j)] -= delta;
      j0 = j1;
    } while (p[static_cast<size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<size_t>(j0)];
      p[static_cast<size_t>(j0)] = p[static_cast<size_t>(j1)];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> out(static_cast<size_t>(n), -1);
  for (int j = 1; j <= k; ++j)
    if (p[static_cast<size_t>(j)] >= 1 && p[static_cast<size_t>(j)] <= n && j <= m)
      out[static_cast<size_t>(p[static_cast<size_t>(j)] - 1)] = j - 1;
  return out;
}

// The angle (degrees) of a skeleton's principal axis: PCA of its nodes and path points.
double principal_angle(const Skeleton& s) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& b : s.bones)
    for (Eigen::Index k = 0; k < b.path.rows(); ++k) pts.emplace_back(b.path(k, 0), b.path(k, 1));
  for (const auto& n : s.nodes) pts.emplace_back(n.x, n.y);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p / static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  const Eigen::Vector2d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
  return std::atan2(axis.y(), axis.x()) * 180 / M_PI;
}

// Every node's leaving angles (degrees, [0, 360)) in the skeleton's PCA frame, in one of its four flips.
std::vector<std::vector<double>> frame_angles(const Skeleton& s, double rotation, int flip) {
  std::vector<std::vector<double>> out(s.nodes.size());
  for (size_t n = 0; n < s.nodes.size(); ++n)
    for (double a : leaving_angles(s, s.nodes[n].id, 1.5, 1.0)) {
      a -= rotation;
      if (flip & 1) a = 180 - a; // mirror along the axis
      if (flip & 2) a = -a;      // mirror across it
      out[n].push_back(std::fmod(std::fmod(a, 360.0) + 360.0, 360.0));
    }
  return out;
}

// A side of the match: its skeleton, its graph and its nodes' angles in the frame tried.
struct Side {
  const Skeleton& s;
  const SkeletonGraph& g;
  std::vector<std::vector<double>> angles;
};

// Step 2 (eq. 7): sub-node lengths, normalised by each skeleton's longest bone, paired largest to largest;
// an unpaired one counts whole.
double step2(const SkeletonGraph& gx, int x, const SkeletonGraph& gy, int y) {
  std::vector<double> a, b;
  for (const auto& l : gx.next[static_cast<size_t>(x)]) a.push_back(l.length / gx.longest);
  for (const auto& l : gy.next[static_cast<size_t>(y)]) b.push_back(l.length / gy.longest);
  std::sort(a.rbegin(), a.rend()), std::sort(b.rbegin(), b.rend());
  double d = 0;
  for (size_t k = 0; k < std::max(a.size(), b.size()); ++k)
    d += std::abs((k < a.size() ? a[k] : 0) - (k < b.size() ? b[k] : 0));
  return d;
}

// Ranks 5 (best) to 1 of each candidate among one reference node's candidates.
std::vector<double> ranks(const std::vector<double>& value, bool larger_better) {
  std::vector<size_t> order(value.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return larger_better ? value[i] > value[j] : value[i] < value[j]; });
  std::vector<double> out(value.size(), 1);
  for (size_t r = 0; r < order.size(); ++r) out[order[r]] = std::max(1.0, 5.0 - static_cast<double>(r));
  return out;
}

struct Result {
  std::vector<NodePair> pairs;
  double total = 0;
};

Result run(const Side& a, const Side& b, const MatchOptions& o) {
  const Skeleton &A = a.s, &B = b.s;
  const size_t na = A.nodes.size(), nb = B.nodes.size();
  std::vector<int> partner(na, -1);
  std::vector<bool> taken(nb, false);
  Result out;
  std::vector<double> w1s(na, 0), w2s(na, 0);
  for (const auto& [r, t] : o.fixed)
    if (a.g.index.count(r) && b.g.index.count(t)) {
      partner[static_cast<size_t>(a.g.index.at(r))] = b.g.index.at(t),
      taken[static_cast<size_t>(b.g.index.at(t))] = true;
    }
  // Matches reference nodes `rs` to target nodes `ts` (both of one label) by w_total, optimally.
  auto match = [&](const std::vector<int>& rs, const std::vector<int>& ts) {
    if (rs.empty() || ts.empty()) return;
    Eigen::MatrixXd w(static_cast<Eigen::Index>(rs.size()), static_cast<Eigen::Index>(ts.size()));
    Eigen::MatrixXd W1 = w, W2 = w;
    for (size_t i = 0; i < rs.size(); ++i) {
      std::vector<double> p, d;
      for (const int t : ts) {
        p.push_back(angles_agreeing(a.angles[static_cast<size_t>(rs[i])], b.angles[static_cast<size_t>(t)], kMinD));
        d.push_back(step2(a.g, rs[i], b.g, t));
      }
      const std::vector<double> r1 = ranks(p, true), r2 = ranks(d, false);
      for (size_t j = 0; j < ts.size(); ++j) {
        W1(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = r1[j];
        W2(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = r2[j];
        w(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = o.eta * r1[j] + o.gamma * r2[j];
      }
    }
    const std::vector<int> col = assign(w);
    for (size_t i = 0; i < rs.size(); ++i) {
      if (col[i] < 0) continue;
      const int r = rs[i], t = ts[static_cast<size_t>(col[i])];
      partner[static_cast<size_t>(r)] = t, taken[static_cast<size_t>(t)] = true;
      w1s[static_cast<size_t>(r)] = W1(static_cast<Eigen::Index>(i), col[i]);
      w2s[static_cast<size_t>(r)] = W2(static_cast<Eigen::Index>(i), col[i]);
    }
  };
  auto free_of = [&](char label, bool reference) {
    std::vector<int> v;
    const Skeleton& s = reference ? A : B;
    for (size_t n = 0; n < s.nodes.size(); ++n)
      if (s.nodes[n].label == label && (reference ? partner[n] < 0 : !taken[n])) v.push_back(static_cast<int>(n));
    return v;
  };
  // The nodes of `label` reached from node n along its lines, not passing another node of the label.
  auto reached = [&](const Side& side, int n, char label) {
    const Skeleton& s = side.s;
    std::vector<int> out, stack{n};
    std::vector<bool> seen(s.nodes.size(), false);
    seen[static_cast<size_t>(n)] = true;
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      for (const auto& l : side.g.next[static_cast<size_t>(x)]) {
        const int y = l.to;
        if (seen[static_cast<size_t>(y)]) continue;
        seen[static_cast<size_t>(y)] = true;
        if (s.nodes[static_cast<size_t>(y)].label == label)
          out.push_back(y);
        else if (s.nodes[static_cast<size_t>(y)].label != 'A')
          stack.push_back(y);
      }
    }
    return out;
  };
  // The trunk first (A), then the branches (C) and twigs (E) along the lines of matched nodes, then what
  // is left of each label.
  match(free_of('A', true), free_of('A', false));
  for (const char label : {'C', 'E'}) {
    for (size_t r = 0; r < na; ++r) {
      if (partner[r] < 0 || A.nodes[r].label == 'E') continue;
      std::vector<int> rs, ts;
      for (const int x : reached(a, static_cast<int>(r), label))
        if (partner[static_cast<size_t>(x)] < 0) rs.push_back(x);
      for (const int y : reached(b, partner[r], label))
        if (!taken[static_cast<size_t>(y)]) ts.push_back(y);
      match(rs, ts);
    }
    match(free_of(label, true), free_of(label, false));
  }
  for (size_t r = 0; r < na; ++r) {
    if (partner[r] < 0) continue;
    NodePair p;
    p.reference = A.nodes[r].id, p.target = B.nodes[static_cast<size_t>(partner[r])].id;
    p.step1 = w1s[r] > 0 ? w1s[r] : 5, p.step2 = w2s[r] > 0 ? w2s[r] : 5; // a pair by hand scores full
    p.score = o.eta * p.step1 + o.gamma * p.step2;
    p.confidence = std::clamp(p.score / (5 * std::max(1e-9, o.eta + o.gamma)), 0.0, 1.0);
    out.total += p.score;
    out.pairs.push_back(p);
  }
  return out;
}

} // namespace

SkeletonMatch match_skeletons_paper(const Skeleton& reference, const Skeleton& target, const MatchOptions& o) {
  for (const auto& [r, t] : o.fixed) {
    if (std::none_of(reference.nodes.begin(), reference.nodes.end(), [&](const auto& n) { return n.id == r; }))
      throw InputError("pairs: the reference has no node " + std::to_string(r));
    if (std::none_of(target.nodes.begin(), target.nodes.end(), [&](const auto& n) { return n.id == t; }))
      throw InputError("pairs: the target has no node " + std::to_string(t));
  }
  const SkeletonGraph ga(reference), gb(target);
  const Side a{reference, ga, frame_angles(reference, principal_angle(reference), 0)};
  const double turn = principal_angle(target);
  Result best;
  best.total = -1;
  for (int flip = 0; flip < 4; ++flip) {
    Result r = run(a, Side{target, gb, frame_angles(target, turn, flip)}, o);
    if (r.total > best.total) best = r;
  }
  SkeletonMatch out;
  out.matcher = "paper";
  out.pairs = best.pairs;
  for (const auto& p : out.pairs) out.confidence += p.confidence / static_cast<double>(out.pairs.size());
  out.measure_c = best.total / (5.0 * std::max<size_t>(1, reference.nodes.size()));
  // Unmatched target nodes follow the nearest matched node along the skeleton (paper 2.4).
  std::vector<bool> matched(target.nodes.size(), false);
  for (const auto& p : out.pairs) matched[static_cast<size_t>(gb.index.at(p.target))] = true;
  for (size_t t = 0; t < target.nodes.size(); ++t) {
    if (matched[t]) continue;
    const std::vector<int> path = gb.path_to(static_cast<int>(t), matched);
    if (path.size() > 1)
      out.followers.emplace_back(target.nodes[t].id, target.nodes[static_cast<size_t>(path.back())].id);
  }
  return out;
}

} // namespace retarget2d
