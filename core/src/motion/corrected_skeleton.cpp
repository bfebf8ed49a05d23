#include "retarget2d/motion/corrected_skeleton.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>

namespace retarget2d {
namespace {

// How far (in its radii) a loose node reads the bend of a joint beside it: the cat gallop's tail kept a
// kink 1.25 to 1.5 radii from its root's joint (reading 6.4 degrees); 2 radii dropped the goat walk's far
// knee (5.2 degrees, a real joint the parts left whole) beside its fetlock's joint.
constexpr double kJointSpan = 1.5;

// Whether segment p0-p1 crosses segment q0-q1.
bool crosses(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
             const Eigen::Vector2d& q1) {
  const auto side = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d u = b - a, v = c - a;
    return u.x() * v.y() - u.y() * v.x();
  };
  return side(p0, p1, q0) * side(p0, p1, q1) <= 0 && side(q0, q1, p0) * side(q0, q1, p1) <= 0;
}

// Whether a polyline (#P by 2) crosses an edge of a border.
bool crosses(const Eigen::MatrixX2d& path, const PartBorder& border) {
  const Eigen::MatrixX4d& g = border.segments;
  for (Eigen::Index k = 0; k + 1 < path.rows(); ++k)
    for (Eigen::Index e = 0; e < g.rows(); ++e)
      if (crosses(path.row(k).transpose(), path.row(k + 1).transpose(), g.block<1, 2>(e, 0).transpose(),
                  g.block<1, 2>(e, 2).transpose()))
        return true;
  return false;
}

// Whether a path crosses any of the borders other than `skip_a` and `skip_b` (those its ends sit on).
bool crosses_borders(const Eigen::MatrixX2d& path, const std::vector<PartBorder>& borders, int skip_a, int skip_b) {
  for (size_t j = 0; j < borders.size(); ++j)
    if (static_cast<int>(j) != skip_a && static_cast<int>(j) != skip_b && crosses(path, borders[j])) return true;
  return false;
}

// The index in skeleton.nodes of the node with id `id` (which exists).
size_t index_of(const Skeleton& s, int id) {
  size_t i = 0;
  while (s.nodes[i].id != id) ++i;
  return i;
}

// Bone `b` oriented to leave node `id`.
Skeleton::Bone leaving(Skeleton::Bone b, int id) {
  if (b.from == id) return b;
  std::swap(b.from, b.to);
  b.path = b.path.colwise().reverse().eval();
  b.radius = b.radius.reverse().eval();
  return b;
}

} // namespace

CorrectedSkeleton corrected_skeleton(const Skeleton& skeleton, const std::vector<PartBorder>& borders,
                                     const Eigen::VectorXd& areas, double reach, double band) {
  CorrectedSkeleton out{skeleton, std::vector<int>(skeleton.nodes.size(), -1)};
  Skeleton& s = out.skeleton;
  std::vector<bool> taken(borders.size(), false);
  auto radius = [&](double r, const PartBorder& b) { return r > 0 ? r : b.thickness / 2; };
  // The part two borders share, or -1.
  const auto shared_part = [&](size_t j, size_t k) {
    const PartBorder &x = borders[j], &y = borders[k];
    return x.a == y.a || x.a == y.b ? x.a : x.b == y.a || x.b == y.b ? x.b : -1;
  };
  // A joint found twice (a thin band of faces between two parts has a border on each side, both sharing
  // the band) is taken once. A shared part of a limb's full width (a shoulder blade between the trunk and
  // the upper arm) is no band, and borders of other parts nearby are other joints: where a near and a far
  // leg part, each has its elbow within the junction's radius.
  auto take = [&](size_t j, double r) {
    for (size_t k = 0; k < borders.size(); ++k) {
      const int p = shared_part(j, k);
      if (p >= 0 && areas(p) <= band * borders[j].thickness * borders[j].thickness &&
          (borders[k].point - borders[j].point).norm() <= std::max(r, borders[j].thickness))
        taken[k] = true;
    }
    taken[j] = true;
  };
  // Parts a seam joins (a border that is no joint: one surface sliding along another) are one side of a
  // joint, so a joint between one part and both halves of a seamed region is the same joint read twice.
  std::vector<int> side(static_cast<size_t>(areas.size()));
  std::iota(side.begin(), side.end(), 0);
  const auto root = [&](int p) {
    while (side[static_cast<size_t>(p)] != p) p = side[static_cast<size_t>(p)];
    return p;
  };
  for (const auto& b : borders)
    if (!b.joint) side[static_cast<size_t>(root(b.a))] = root(b.b);
  const auto across = [&](size_t j, int p) { return root(borders[j].a == p ? borders[j].b : borders[j].a); };
  // Where a node at p (reach r) takes joint j: the mean, weighted by turn, of j and every joint within half
  // of r that reads the same (each found from one that does), all of them taken. Further off it is another
  // joint: the walking cat's legs fold against each other 72 pixels above its hind junction (157 degrees).
  const auto pooled = [&](size_t j, const Eigen::Vector2d& p, double r) {
    std::vector<size_t> same{j};
    for (size_t i = 0; i < same.size(); ++i)
      for (size_t k = 0; k < borders.size(); ++k) {
        if (!borders[k].joint || taken[k] || (borders[k].point - p).norm() > 0.5 * r ||
            std::find(same.begin(), same.end(), k) != same.end())
          continue;
        const int part = shared_part(same[i], k);
        if (part >= 0 && across(same[i], part) == across(k, part)) same.push_back(k);
      }
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double weight = 0;
    for (const size_t k : same) sum += borders[k].turn * borders[k].point, weight += borders[k].turn, taken[k] = true;
    return weight > 0 ? Eigen::Vector2d(sum / weight) : borders[j].point;
  };

  // Nearest pairs first, so two nodes never claim one joint and a node takes its closest.
  struct Candidate {
    double d;
    size_t node, border;
  };
  std::vector<Candidate> candidates;
  for (size_t n = 0; n < s.nodes.size(); ++n) {
    if (s.nodes[n].label == 'E') continue;
    const Eigen::Vector2d p(s.nodes[n].x, s.nodes[n].y);
    for (size_t j = 0; j < borders.size(); ++j) {
      if (!borders[j].joint) continue;
      const double d = (borders[j].point - p).norm();
      // A junction leaves a joint nearer another junction to that one: two junctions never meet on one spot.
      bool nearer = false;
      for (size_t m = 0; m < s.nodes.size() && !nearer && s.nodes[n].label == 'A'; ++m)
        nearer = m != n && s.nodes[m].label == 'A' &&
                 (borders[j].point - Eigen::Vector2d(s.nodes[m].x, s.nodes[m].y)).norm() < d;
      if (!nearer && d <= reach * radius(s.nodes[n].radius, borders[j])) candidates.push_back({d, n, j});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
  for (const auto& c : candidates) {
    if (out.joint[c.node] >= 0 || taken[c.border]) continue;
    out.joint[c.node] = static_cast<int>(c.border);
    auto& n = s.nodes[c.node];
    const double r = reach * radius(n.radius, borders[c.border]);
    const Eigen::Vector2d at = pooled(c.border, Eigen::Vector2d(n.x, n.y), r);
    take(c.border, r);
    n.x = at.x(), n.y = at.y();
    for (auto& b : s.bones) {
      if (b.from == n.id) b.path.row(0) << n.x, n.y;
      if (b.to == n.id) b.path.row(b.path.rows() - 1) << n.x, n.y;
    }
  }

  // A bone crosses a joint where it crosses the joint's border, or where it slips from one of the joint's
  // parts into a part that moves with the other (their border turns less than any joint does) across a
  // border shorter than the joint's limb is thick: the walking cat's merged hind legs run from the near
  // thigh into the near shank across 15 pixels at the end of the shank's seam, beside the stifle's border.
  double least = std::numeric_limits<double>::infinity();
  for (const auto& b : borders)
    if (b.joint) least = std::min(least, b.turn);
  std::set<std::pair<int, int>> together;
  for (const auto& b : borders)
    if (!b.joint && b.turn < least) together.insert({b.a, b.b});
  const auto moves_with = [&](int p, int q) { return p == q || together.count({std::min(p, q), std::max(p, q)}); };
  const auto crossing = [&](const Eigen::MatrixX2d& path, const PartBorder& x) {
    if (crosses(path, x)) return true;
    for (const auto& k : borders)
      if (!k.joint && k.length < x.thickness &&
          ((k.a == x.a && moves_with(k.b, x.b)) || (k.b == x.a && moves_with(k.a, x.b)) ||
           (k.a == x.b && moves_with(k.b, x.a)) || (k.b == x.b && moves_with(k.a, x.a))) &&
          crosses(path, k))
        return true;
    return false;
  };

  // Joints no node took, those that turn most first: a connection node where a bone passes close, away
  // from the bone's own ends.
  std::vector<size_t> order(borders.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return borders[a].turn > borders[b].turn; });
  for (const size_t j : order) {
    if (!borders[j].joint || taken[j]) continue;
    const Eigen::Vector2d q = borders[j].point;
    double best = std::numeric_limits<double>::infinity();
    size_t bone = 0;
    Eigen::Index at = 0;
    for (size_t i = 0; i < s.bones.size(); ++i) {
      const auto& b = s.bones[i];
      // A bone that crosses the joint takes it within its full reach, one that passes beside it only within
      // half of it (a joint turning 10 degrees on the belly is not one of the spine's).
      const bool crossed = crossing(b.path, borders[j]);
      for (Eigen::Index k = 1; k + 1 < b.path.rows(); ++k) {
        const double d = (b.path.row(k).transpose() - q).norm();
        const double r = b.radius.size() == b.path.rows() && b.radius(k) > 0 ? b.radius(k) : borders[j].thickness / 2;
        if (d <= (crossed ? reach : 0.5 * reach) * r && d < best) best = d, bone = i, at = k;
      }
    }
    if (!std::isfinite(best)) continue;
    const Skeleton::Bone& passing = s.bones[bone];
    // Not at either end: within its radius of an end that sits on a joint of the same parts (that end is
    // this joint already), or within half of it (too close to tell).
    const double r =
        passing.radius.size() == passing.path.rows() && passing.radius(at) > 0 ? passing.radius(at)
                                                                                : borders[j].thickness / 2;
    const auto at_end = [&](int id) {
      const size_t e = index_of(s, id);
      const double d = (Eigen::Vector2d(s.nodes[e].x, s.nodes[e].y) - q).norm();
      const int k = out.joint[e];
      return d < 0.5 * r || (d < r && (k < 0 || shared_part(j, static_cast<size_t>(k)) >= 0));
    };
    if (at_end(passing.from) || at_end(passing.to)) continue;
    split_bone(s, bone, at, q, r);
    out.joint.push_back(static_cast<int>(j));
    take(j, reach * r);
  }
  return out;
}

void drop_still_connections(CorrectedSkeleton& out, const std::vector<PartBorder>& borders,
                            const Eigen::VectorXd& bends, double still, double span) {
  Skeleton& s = out.skeleton;
  std::vector<double> bend(bends.data(), bends.data() + bends.size());
  bend.resize(s.nodes.size(), std::numeric_limits<double>::quiet_NaN());
  const auto loose = [&](size_t i) {
    return s.nodes[i].label == 'C' && out.joint[i] == CorrectedSkeleton::none && bones_at(s, s.nodes[i].id).size() == 2;
  };
  for (size_t n = 0; n < s.nodes.size();) {
    if (!loose(n)) {
      ++n;
      continue;
    }
    // Walk both ways through other loose connection nodes to the stretch's ends. A loose node within
    // `span` radii that bends more reads the same bend (their sides overlap), and so does a joint within
    // kJointSpan radii.
    const std::vector<int> two = bones_at(s, s.nodes[n].id);
    std::vector<Eigen::MatrixX2d> paths;
    std::vector<size_t> ends;
    bool second = false;
    for (const int b0 : two) {
      Skeleton::Bone run = leaving(s.bones[static_cast<size_t>(b0)], s.nodes[n].id);
      Eigen::MatrixX2d path = run.path;
      size_t at = index_of(s, run.to);
      double arc = bone_length(run);
      while (loose(at) && at != n) {
        second = second || (arc <= span * s.nodes[n].radius && bend[at] > bend[n]);
        const std::vector<int> next = bones_at(s, s.nodes[at].id);
        const Skeleton::Bone& back = s.bones[static_cast<size_t>(next[0])];
        const bool same = (back.from == run.from && back.to == run.to) || (back.from == run.to && back.to == run.from);
        run = leaving(s.bones[static_cast<size_t>(same ? next[1] : next[0])], s.nodes[at].id);
        path.conservativeResize(path.rows() + run.path.rows() - 1, Eigen::NoChange);
        path.bottomRows(run.path.rows() - 1) = run.path.bottomRows(run.path.rows() - 1);
        arc += bone_length(run);
        at = index_of(s, run.to);
      }
      second = second || (out.joint[at] != CorrectedSkeleton::none && arc <= kJointSpan * s.nodes[n].radius);
      paths.push_back(path);
      ends.push_back(at);
    }
    const auto joint = [&](size_t e) { return out.joint[e] != CorrectedSkeleton::none; };
    const auto bounded = [&](size_t e) { return joint(e) || s.nodes[e].label == 'E'; };
    const bool rigid = ends[0] != ends[1] && bounded(ends[0]) && bounded(ends[1]) &&
                       (joint(ends[0]) || joint(ends[1])) &&
                       !crosses_borders(paths[0], borders, out.joint[ends[0]], out.joint[ends[1]]) &&
                       !crosses_borders(paths[1], borders, out.joint[ends[0]], out.joint[ends[1]]);
    if (!rigid || !(bend[n] < still || second)) {
      ++n;
      continue;
    }
    // One bone in place of the two: the first's path reversed to end at this node, then the second's.
    const int id = s.nodes[n].id;
    const Skeleton::Bone a = leaving(s.bones[static_cast<size_t>(two[0])], id);
    const Skeleton::Bone b = leaving(s.bones[static_cast<size_t>(two[1])], id);
    Skeleton::Bone merged = leaving(a, a.to);
    merged.to = b.to;
    merged.path.conservativeResize(a.path.rows() + b.path.rows() - 1, Eigen::NoChange);
    merged.path.bottomRows(b.path.rows() - 1) = b.path.bottomRows(b.path.rows() - 1);
    if (a.radius.size() == a.path.rows() && b.radius.size() == b.path.rows()) {
      merged.radius.conservativeResize(merged.path.rows());
      merged.radius.tail(b.radius.size() - 1) = b.radius.tail(b.radius.size() - 1);
    } else {
      merged.radius.resize(0);
    }
    merged.id = s.bones[static_cast<size_t>(two[0])].id;
    s.bones[static_cast<size_t>(two[0])] = merged;
    s.bones.erase(s.bones.begin() + two[1]);
    s.nodes.erase(s.nodes.begin() + static_cast<std::ptrdiff_t>(n));
    out.joint.erase(out.joint.begin() + static_cast<std::ptrdiff_t>(n));
    bend.erase(bend.begin() + static_cast<std::ptrdiff_t>(n));
  }
}

} // namespace retarget2d
