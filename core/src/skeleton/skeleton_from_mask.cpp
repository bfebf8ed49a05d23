#include "retarget2d/skeleton/skeleton_from_mask.h"

#include "retarget2d/error.h"
#include "retarget2d/mesh/outline.h"
#include "retarget2d/skeleton/curve_evolution.h"
#include "retarget2d/skeleton/medial_axis.h"
#include "retarget2d/skeleton/node_labels.h"

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace retarget2d {
namespace {

// Samples a closed polygon evenly, about every `h` along its length, from the vertex farthest from its
// centroid and with a step that divides the perimeter: the samples, and so the skeleton, do not depend on
// where the traced loop happens to start or which way it runs (the same drawing mirrored or turned).
Eigen::MatrixX2d resample(const Eigen::MatrixX2d& P, double h) {
  const Eigen::Index n = P.rows();
  double perimeter = 0;
  for (Eigen::Index i = 0; i < n; ++i) perimeter += (P.row((i + 1) % n) - P.row(i)).norm();
  const Eigen::RowVector2d centre = P.colwise().mean();
  Eigen::Index first = 0;
  (P.rowwise() - centre).rowwise().squaredNorm().maxCoeff(&first);
  const Eigen::Index count = std::max<Eigen::Index>(1, std::lround(perimeter / h));
  const double step = perimeter / static_cast<double>(count);
  Eigen::MatrixX2d S(count, 2);
  Eigen::Index k = 0;
  double t = 0; // arc length from `first` to the next sample, along the current edge
  for (Eigen::Index e = 0; e < n && k < count; ++e) {
    const Eigen::RowVector2d a = P.row((first + e) % n), b = P.row((first + e + 1) % n);
    const double len = (b - a).norm();
    for (; t < len && k < count; t += step) S.row(k++) = a + (b - a) * (t / len);
    t -= len;
  }
  return S.topRows(k);
}

// The skeleton while it is cleaned: nodes and bones that can die, merge and split.
struct Graph {
  struct Node {
    Eigen::Vector2d p;
    double r = 0;
    bool alive = true;
  };
  struct Bone {
    int a = 0, b = 0;
    std::vector<Eigen::Vector2d> path; // from a to b
    std::vector<double> r;
    bool alive = true;
  };
  std::vector<Node> nodes;
  std::vector<Bone> bones;

  std::vector<int> at(int n) const {
    std::vector<int> out;
    for (size_t i = 0; i < bones.size(); ++i)
      if (bones[i].alive && (bones[i].a == n || bones[i].b == n)) out.push_back(static_cast<int>(i));
    return out;
  }
  int degree(int n) const {
    int d = 0;
    for (const int i : at(n)) d += bones[i].a == bones[i].b ? 2 : 1;
    return d;
  }
  static double length(const Bone& b) {
    double len = 0;
    for (size_t i = 1; i < b.path.size(); ++i) len += (b.path[i] - b.path[i - 1]).norm();
    return len;
  }
  // Bone i as seen from node n: its path starting at n.
  Bone from(int i, int n) const {
    Bone b = bones[i];
    if (b.a != n) {
      std::reverse(b.path.begin(), b.path.end()), std::reverse(b.r.begin(), b.r.end());
      std::swap(b.a, b.b);
    }
    return b;
  }
  // Joins the two bones of every node with exactly two (not a loop) into one.
  void dissolve_connections() {
    for (size_t n = 0; n < nodes.size(); ++n) {
      if (!nodes[n].alive) continue;
      const auto bs = at(static_cast<int>(n));
      if (bs.size() != 2) continue;
      Bone x = from(bs[0], static_cast<int>(n)), y = from(bs[1], static_cast<int>(n));
      if (x.b == static_cast<int>(n) || y.b == static_cast<int>(n)) continue; // a loop through n
      std::reverse(x.path.begin(), x.path.end()), std::reverse(x.r.begin(), x.r.end());
      Bone joined{x.b, y.b, x.path, x.r, true};
      joined.path.insert(joined.path.end(), y.path.begin() + 1, y.path.end());
      joined.r.insert(joined.r.end(), y.r.begin() + 1, y.r.end());
      bones[bs[0]].alive = bones[bs[1]].alive = false;
      nodes[n].alive = false;
      bones.push_back(joined);
    }
  }
};

// Chains of the medial axis between its vertices of degree other than 2, on its largest component.
Graph chains(const MedialAxis& axis) {
  const Eigen::Index m = axis.points.rows();
  std::vector<std::vector<int>> adj(m);
  for (const auto& e : axis.edges)
    if (e[0] != e[1]) adj[e[0]].push_back(e[1]), adj[e[1]].push_back(e[0]);
  for (auto& a : adj) std::sort(a.begin(), a.end()), a.erase(std::unique(a.begin(), a.end()), a.end());
  // Largest connected component.
  std::vector<int> comp(m, -1);
  int best = -1, best_size = 0;
  for (Eigen::Index s = 0, c = 0; s < m; ++s) {
    if (comp[s] >= 0 || adj[s].empty()) continue;
    int size = 0;
    std::queue<int> q;
    q.push(static_cast<int>(s)), comp[s] = static_cast<int>(c);
    while (!q.empty()) {
      const int u = q.front();
      q.pop(), ++size;
      for (const int v : adj[u])
        if (comp[v] < 0) comp[v] = static_cast<int>(c), q.push(v);
    }
    if (size > best_size) best_size = size, best = static_cast<int>(c);
    ++c;
  }
  Graph g;
  if (best < 0) return g;
  std::map<int, int> node_of;
  auto node = [&](int v) {
    auto [it, added] = node_of.try_emplace(v, static_cast<int>(g.nodes.size()));
    if (added) g.nodes.push_back({axis.points.row(v).transpose(), axis.radius(v), true});
    return it->second;
  };
  auto is_node = [&](int v) { return adj[v].size() != 2; };
  std::vector<int> starts;
  for (Eigen::Index v = 0; v < m; ++v)
    if (comp[v] == best && is_node(static_cast<int>(v))) starts.push_back(static_cast<int>(v));
  if (starts.empty()) // a ring: start anywhere on it
    for (Eigen::Index v = 0; v < m && starts.empty(); ++v)
      if (comp[v] == best) starts.push_back(static_cast<int>(v));
  std::set<std::pair<int, int>> walked;
  for (const int s : starts)
    for (const int first : adj[s]) {
      if (walked.count({s, first})) continue;
      Graph::Bone b;
      b.path = {axis.points.row(s).transpose()}, b.r = {axis.radius(s)};
      int prev = s, cur = first;
      walked.insert({s, first}), walked.insert({first, s});
      while (true) {
        b.path.push_back(axis.points.row(cur).transpose()), b.r.push_back(axis.radius(cur));
        if (is_node(cur) || cur == s) break;
        const int next = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
        walked.insert({cur, next}), walked.insert({next, cur});
        prev = cur, cur = next;
      }
      b.a = node(s), b.b = node(cur);
      g.bones.push_back(b);
    }
  return g;
}

// The arc-length point of a path at distance d from its start (its end when shorter).
Eigen::Vector2d along(const std::vector<Eigen::Vector2d>& path, double d) {
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).norm();
    if (d <= len && len > 0) return path[i - 1] + (path[i] - path[i - 1]) * (d / len);
    d -= len;
  }
  return path.back();
}

// The last point inside the mask on the ray from p along unit direction d.
Eigen::Vector2d run_to_outline(Eigen::Vector2d p, const Eigen::Vector2d& d, const cv::Mat& mask) {
  for (int step = 0; step < 4 * (mask.cols + mask.rows); ++step) {
    const Eigen::Vector2d q = p + 0.5 * d;
    const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
    if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows || !mask.at<uchar>(y, x)) break;
    p = q;
  }
  return p;
}

double angle_of(const Eigen::Vector2d& v) {
  return std::atan2(v.y(), v.x()) * 180 / M_PI;
}

double angle_between(double a, double b) {
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

// Merges junctions joined by a short straight line (method 2.2), the shortest first (relative to the
// smaller junction's radius), until none is left: each merge moves the merged node and so changes the
// next, and an order by bone index was the order the medial axis was traced in, which a mirror image
// reverses.
void merge_duplicate_junctions(Graph& g, const SkeletonOptions& o) {
  for (;;) {
    double shortest = INFINITY;
    int best = -1;
    for (size_t i = 0; i < g.bones.size(); ++i) {
      const auto& b = g.bones[i];
      if (!b.alive || b.a == b.b || g.degree(b.a) < 3 || g.degree(b.b) < 3) continue;
      // Against the smaller of the two: merges must not cascade across a bulky body into one star.
      const double len = Graph::length(b), rel = len / std::min(g.nodes[b.a].r, g.nodes[b.b].r);
      if (rel >= o.merge || rel >= shortest) continue;
      // Duplicate junctions: the line leaves one at a and the other at a + 180 degrees.
      const double out_a = angle_of(along(b.path, 0.5 * len) - g.nodes[b.a].p);
      const std::vector<Eigen::Vector2d> back(b.path.rbegin(), b.path.rend());
      const double out_b = angle_of(along(back, 0.5 * len) - g.nodes[b.b].p);
      if (angle_between(out_a, out_b + 180) > 30) continue; // the line bends: two real junctions
      shortest = rel, best = static_cast<int>(i);
    }
    if (best < 0) return;
    auto& b = g.bones[static_cast<size_t>(best)];
    const int keep = b.a, gone = b.b;
    const double r = std::max(g.nodes[keep].r, g.nodes[gone].r);
    g.nodes[keep].p = 0.5 * (g.nodes[keep].p + g.nodes[gone].p), g.nodes[keep].r = r;
    g.nodes[gone].alive = false, b.alive = false;
    // Bones of either junction now start at the merged one: a short step onto their old paths.
    for (auto& o2 : g.bones) {
      if (!o2.alive) continue;
      if (o2.a == gone || o2.a == keep) {
        o2.a = keep, o2.path.insert(o2.path.begin(), g.nodes[keep].p), o2.r.insert(o2.r.begin(), r);
      }
      if (o2.b == gone || o2.b == keep) o2.b = keep, o2.path.push_back(g.nodes[keep].p), o2.r.push_back(r);
    }
    g.dissolve_connections();
  }
}

// Nodes at one place are one node. A junction merged into its neighbour leaves the bones that left it
// running side by side from the merged node along one path, and a later split puts a connection node on
// each at the same point: twins of degree two where one junction of degree three should be (the GLID
// deer's hip, its tail and hind leg each hanging from the chest). Fuses them, and drops a bone that now
// repeats another between the same two nodes.
void fuse_twin_nodes(Skeleton& s) {
  std::map<int, int> into; // node id -> the id it is fused into
  for (size_t i = 0; i < s.nodes.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const double d = std::hypot(s.nodes[i].x - s.nodes[j].x, s.nodes[i].y - s.nodes[j].y);
      if (d < 1e-6 * std::max(1.0, s.nodes[i].radius) && !into.count(s.nodes[j].id)) {
        into[s.nodes[i].id] = s.nodes[j].id;
        break;
      }
    }
  if (into.empty()) return;
  std::vector<Skeleton::Bone> bones;
  for (auto b : s.bones) {
    if (into.count(b.from)) b.from = into[b.from];
    if (into.count(b.to)) b.to = into[b.to];
    const bool repeated = std::any_of(bones.begin(), bones.end(), [&](const Skeleton::Bone& o) {
      return (o.from == b.from && o.to == b.to) || (o.from == b.to && o.to == b.from);
    });
    if (b.from != b.to && !repeated) bones.push_back(b);
  }
  s.bones = bones;
  std::vector<Skeleton::Node> nodes;
  for (const auto& n : s.nodes)
    if (!into.count(n.id)) nodes.push_back(n);
  // Ids stay 0 .. #nodes-1 in order.
  std::map<int, int> id;
  for (size_t k = 0; k < nodes.size(); ++k) id[nodes[k].id] = static_cast<int>(k), nodes[k].id = static_cast<int>(k);
  for (auto& b : bones) b.from = id.at(b.from), b.to = id.at(b.to);
  for (size_t k = 0; k < bones.size(); ++k) bones[k].id = static_cast<int>(k);
  s.nodes = nodes, s.bones = bones;
}

// True when the straight line from a to b stays inside the mask (`near`: the mask grown by a pixel, so
// that a chord between two points on the outline, along a flat sole, does not depend on how its pixels
// round: the same drawing mirrored rounded them the other way).
bool chord_inside(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Mat& near) {
  const int steps = static_cast<int>(std::ceil((b - a).norm())) + 1;
  for (int i = 1; i < steps; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= near.cols || y >= near.rows || !near.at<uchar>(y, x)) return false;
  }
  return true;
}

// Tip clusters: a junction with one limb coming in and two or more short end branches whose ends see each
// other across the inside of the shape is one tip with several corners (toe, heel and sole of a paw, a
// flat hoof, the round end of a tail). One straight branch to the outline replaces them: the end node
// lands on the tip's apex, not on a corner. Ends with a notch between them (two ears, a muzzle beside a
// mane) are separate tips and stay.
void merge_tip_clusters(Graph& g, const cv::Mat& mask, double fork) {
  cv::Mat near;
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t n = 0; n < g.nodes.size(); ++n) {
      const auto bs = g.at(static_cast<int>(n));
      if (!g.nodes[n].alive || bs.size() < 3) continue;
      std::vector<int> ends, others;
      for (const int i : bs) {
        const int other = g.bones[i].a == static_cast<int>(n) ? g.bones[i].b : g.bones[i].a;
        const bool end = g.degree(other) == 1 && Graph::length(g.bones[i]) < fork * g.nodes[n].r;
        (end ? ends : others).push_back(i);
      }
      if (others.size() != 1 || ends.size() < 2) continue;
      auto tip = [&](int i) { return g.nodes[g.bones[i].a == static_cast<int>(n) ? g.bones[i].b : g.bones[i].a].p; };
      bool one_tip = true;
      for (size_t x = 0; x < ends.size() && one_tip; ++x)
        for (size_t y = x + 1; y < ends.size() && one_tip; ++y)
          one_tip = chord_inside(tip(ends[x]), tip(ends[y]), near);
      if (!one_tip) continue;
      // The apex: through the corners' middle (a hoof's sole, a round tail end), or at the one corner that
      // reaches clearly further past the junction's disc than any other (a paw's toe: the heel's corners
      // reach only to the disc's rim, the toe a tip radius or more past it; a short muzzle out of a domed
      // head, 0.42 to 0.47 r past the crown's corners, whose middle put the head's end on the crown).
      // Measured from a point up the limb instead, the heel of a hind paw slanting back won over its toe.
      const Eigen::Vector2d j = g.nodes[n].p;
      const double r = g.nodes[n].r;
      Eigen::Vector2d mid = Eigen::Vector2d::Zero();
      double first = -INFINITY, second = -INFINITY;
      int toe = -1;
      for (const int i : ends) {
        mid += tip(i) / static_cast<double>(ends.size());
        const double reach = (tip(i) - j).norm() - r;
        if (reach > first)
          second = first, first = reach, toe = i;
        else
          second = std::max(second, reach);
        g.bones[i].alive = false;
        g.nodes[g.bones[i].a == static_cast<int>(n) ? g.bones[i].b : g.bones[i].a].alive = false;
      }
      if (first - second > 0.35 * r) mid = tip(toe);
      if ((mid - j).norm() <= 0) continue;
      const Eigen::Vector2d apex = run_to_outline(j, (mid - j).normalized(), mask);
      const int e = static_cast<int>(g.nodes.size());
      g.nodes.push_back({apex, g.nodes[n].r, true});
      g.bones.push_back({static_cast<int>(n), e, {j, apex}, {g.nodes[n].r, 0.0}, true});
      changed = true;
    }
    g.dissolve_connections();
  }
}

// Removes end branches that, run out to the outline, reach less than `spur` r past the inscribed circle of
// the junction they leave: a bump of the outline, or the second of two corners of one rounded tip.
void prune_spurs(Graph& g, const SkeletonOptions& o) {
  for (bool changed = true; changed;) {
    changed = false;
    // Spurs, shortest first, so two bumps at one junction do not keep each other.
    std::vector<std::pair<double, int>> spurs;
    for (size_t i = 0; i < g.bones.size(); ++i) {
      const auto& b = g.bones[i];
      if (!b.alive || b.a == b.b) continue;
      const int da = g.degree(b.a), db = g.degree(b.b);
      if ((da == 1) == (db == 1)) continue; // not an end branch (or a lone bone)
      const int junction = da == 1 ? b.b : b.a;
      const double reach = Graph::length(b) - g.nodes[junction].r;
      if (reach < o.spur * g.nodes[junction].r) spurs.emplace_back(reach / g.nodes[junction].r, static_cast<int>(i));
    }
    std::sort(spurs.begin(), spurs.end());
    for (const auto& [reach, i] : spurs) {
      const auto& b = g.bones[i];
      const int end = g.degree(b.a) == 1 ? b.a : b.b, junction = end == b.a ? b.b : b.a;
      if (!b.alive || g.degree(junction) < 3) continue; // its junction has become a plain bend
      g.bones[i].alive = false, g.nodes[end].alive = false;
      changed = true;
    }
    g.dissolve_connections();
  }
}

// Removes, least first, end branches whose discs cover less of the shape that no other bone's discs cover
// than `keep` times the square of the junction's radius: bumps of a round rump or chest, found as several
// corners, each of which the others make redundant. The discs are drawn at the working resolution with
// sub-pixel centres and radii: on a coarser raster the few pixels such a bump covers alone rounded one
// way in the drawing and the other in its mirror image.
void prune_by_area(Graph& g, const cv::Size& size, double keep) {
  constexpr int bits = 4; // sub-pixel precision of cv::circle
  constexpr double unit = 1 << bits;
  for (;;) {
    // Each bone's discs, drawn over the bounding box of its discs; how many bones cover each pixel.
    std::vector<cv::Rect> box(g.bones.size());
    std::vector<cv::Mat> cover(g.bones.size());
    cv::Mat count = cv::Mat::zeros(size, CV_8U);
    for (size_t i = 0; i < g.bones.size(); ++i) {
      const auto& b = g.bones[i];
      if (!b.alive) continue;
      Eigen::AlignedBox2d extent;
      for (size_t k = 0; k < b.path.size(); ++k) {
        const Eigen::Vector2d r = Eigen::Vector2d::Constant(b.r[k]);
        extent.extend(b.path[k] - r).extend(b.path[k] + r);
      }
      const Eigen::Vector2d lo = extent.min().array().floor(), hi = extent.max().array().ceil() + 1;
      box[i] = cv::Rect(cv::Point(static_cast<int>(lo.x()), static_cast<int>(lo.y())),
                        cv::Point(static_cast<int>(hi.x()), static_cast<int>(hi.y()))) &
               cv::Rect(cv::Point(0, 0), size);
      if (box[i].empty()) continue;
      cover[i] = cv::Mat::zeros(box[i].size(), CV_8U);
      for (size_t k = 0; k < b.path.size(); ++k)
        if (b.r[k] > 0) {
          const Eigen::Vector2d c = (b.path[k] - Eigen::Vector2d(box[i].x, box[i].y)) * unit;
          cv::circle(cover[i], cv::Point(cvRound(c.x()), cvRound(c.y())), cvRound(b.r[k] * unit), 1, cv::FILLED,
                     cv::LINE_8, bits);
        }
      count(box[i]) += cover[i];
    }
    double least = keep;
    int worst = -1;
    for (size_t i = 0; i < g.bones.size(); ++i) {
      const auto& b = g.bones[i];
      if (!b.alive || b.a == b.b || cover[i].empty()) continue;
      const int da = g.degree(b.a), db = g.degree(b.b);
      if ((da == 1) == (db == 1)) continue;
      const int junction = da == 1 ? b.b : b.a;
      if (g.degree(junction) < 3) continue;
      const double rj = g.nodes[junction].r;
      const double unique = cv::countNonZero(cover[i] & (count(box[i]) == 1)) / (rj * rj);
      if (unique < least) least = unique, worst = static_cast<int>(i);
    }
    if (worst < 0) return;
    auto& b = g.bones[worst];
    b.alive = false;
    g.nodes[g.degree(b.a) == 0 ? b.a : b.b].alive = false;
    g.dissolve_connections();
  }
}

// Runs each end branch on to the outline, as Bai et al.'s branches reach the contour: the end node lands
// at the tip of the foot, the muzzle, the tail. Inside the inscribed disc of a rounded tip the medial
// axis hooks off to a corner, so that last stretch (one tip radius) is replaced by a straight run along
// the branch's direction just before it.
void reach_outline(Graph& g, const cv::Mat& mask) {
  for (auto& b : g.bones) {
    if (!b.alive) continue;
    for (const bool at_b : {false, true}) {
      const int n = at_b ? b.b : b.a;
      if (g.degree(n) != 1) continue;
      if (at_b) std::reverse(b.path.begin(), b.path.end()), std::reverse(b.r.begin(), b.r.end());
      // b.path now starts at the end node.
      const double r_tip = std::max(1.0, b.r.front()), length = Graph::length(b);
      const double keep = std::min(r_tip, 0.5 * length);
      const Eigen::Vector2d start = along(b.path, keep), back = along(b.path, std::min(3 * r_tip, length));
      Eigen::Vector2d d = start - back;
      if (d.norm() > 0) {
        const Eigen::Vector2d p = run_to_outline(start, d.normalized(), mask);
        // Drop the hook: every path point closer to the tip (along the path) than `keep`.
        double arc = 0;
        size_t first = 1;
        for (; first < b.path.size(); ++first) {
          arc += (b.path[first] - b.path[first - 1]).norm();
          if (arc > keep) break;
        }
        std::vector<Eigen::Vector2d> path{p, start};
        std::vector<double> r{0.0, b.r[std::min(first, b.r.size() - 1)]};
        path.insert(path.end(), b.path.begin() + static_cast<long>(std::min(first, b.path.size() - 1)), b.path.end());
        r.insert(r.end(), b.r.begin() + static_cast<long>(std::min(first, b.r.size() - 1)), b.r.end());
        b.path = path, b.r = r;
        g.nodes[n].p = p;
        g.nodes[n].r = r_tip; // the tip's own thickness labels it, not zero
      }
      if (at_b) std::reverse(b.path.begin(), b.path.end()), std::reverse(b.r.begin(), b.r.end());
    }
  }
}

// Douglas-Peucker corner indices of a path (both ends included).
void simplify(const std::vector<Eigen::Vector2d>& P, size_t i, size_t j, double tol, std::vector<size_t>& out) {
  double worst = 0;
  size_t at = i;
  const Eigen::Vector2d a = P[i], d = P[j] - P[i];
  const double len = d.norm();
  for (size_t k = i + 1; k < j; ++k) {
    const Eigen::Vector2d v = P[k] - a;
    const double dist = len > 0 ? std::abs(d.x() * v.y() - d.y() * v.x()) / len : v.norm();
    if (dist > worst) worst = dist, at = k;
  }
  if (worst <= tol) return;
  simplify(P, i, at, tol, out);
  out.push_back(at);
  simplify(P, at, j, tol, out);
}

// Splits each bone where its path turns by more than `bend` degrees: connection nodes at knees and hocks.
// No cut falls inside the label circle (`circle` r) of a node, its own or either end's: the circle test
// could not see it.
void split_at_bends(Graph& g, double bend, double circle) {
  const size_t count = g.bones.size();
  for (size_t i = 0; i < count; ++i) {
    if (!g.bones[i].alive) continue;
    const Graph::Bone b = g.bones[i];
    std::vector<double> sorted_r(b.r.begin(), b.r.end());
    std::nth_element(sorted_r.begin(), sorted_r.begin() + sorted_r.size() / 2, sorted_r.end());
    const double tol = std::max(1.0, 0.5 * sorted_r[sorted_r.size() / 2]);
    std::vector<size_t> corners{0};
    simplify(b.path, 0, b.path.size() - 1, tol, corners);
    corners.push_back(b.path.size() - 1);
    std::vector<double> arc(b.path.size(), 0.0);
    for (size_t k = 1; k < b.path.size(); ++k) arc[k] = arc[k - 1] + (b.path[k] - b.path[k - 1]).norm();
    // Strongest bend first, each cut clear of the bone's ends and of the cuts already made: the same cuts
    // whichever way the bone runs (walking it from one end cut the first bend past the end's circle, and
    // the same drawing mirrored walked it from the other end).
    const double ra = circle * g.nodes[b.a].r, rb = circle * g.nodes[b.b].r;
    std::vector<std::pair<double, size_t>> bends;
    for (size_t k = 1; k + 1 < corners.size(); ++k) {
      const Eigen::Vector2d in = b.path[corners[k]] - b.path[corners[k - 1]];
      const Eigen::Vector2d out = b.path[corners[k + 1]] - b.path[corners[k]];
      const double turn = angle_between(angle_of(in), angle_of(out));
      if (turn > bend) bends.emplace_back(-turn, corners[k]);
    }
    std::sort(bends.begin(), bends.end());
    std::vector<size_t> cuts;
    for (const auto& [turn, c] : bends) {
      const double own = circle * b.r[c];
      bool clear = arc[c] > std::max(ra, own) && arc.back() - arc[c] > std::max(rb, own);
      for (const size_t d : cuts) clear = clear && std::abs(arc[c] - arc[d]) > std::max(own, circle * b.r[d]);
      if (clear) cuts.push_back(c);
    }
    std::sort(cuts.begin(), cuts.end());
    if (cuts.empty()) continue;
    g.bones[i].alive = false;
    int from = b.a;
    size_t start = 0;
    cuts.push_back(b.path.size() - 1);
    for (const size_t c : cuts) {
      int to = b.b;
      if (c != b.path.size() - 1) {
        to = static_cast<int>(g.nodes.size());
        g.nodes.push_back({b.path[c], b.r[c], true});
      }
      Graph::Bone piece{
          from, to, {b.path.begin() + start, b.path.begin() + c + 1}, {b.r.begin() + start, b.r.begin() + c + 1}, true};
      g.bones.push_back(piece);
      from = to, start = c;
    }
  }
}

// Splits each end branch (a limb) at its knee, where its thickness profile kinks: a straight leg still
// narrows at the knee, from a tapering forearm to an even cannon. r(s) along a bone is fitted by two lines
// meeting at the best breakpoint, and a connection node goes there when the bone is a long one for its
// thickness or its profile kinks. On the chain's last bone: when the two slopes (dimensionless, r per unit
// of length) differ by more than `kink`, or the bone, from where it leaves the body, is longer than `limb`
// times its median r (a limb drawn straight and even still has a knee). On a bone above a connection node
// (a thigh above a hock, a tail above its bend): when it is longer, end to end, than `upper` times its
// median r. No cut inside a node's label circle.
void split_at_kinks(Graph& g, double kink, double limb, double upper, double circle) {
  // Every bone of an end chain (from a junction through connection nodes to an end), each oriented away
  // from the junction: the bend split may already have cut a limb at its fetlock or hock, leaving the
  // long bone above it, where the knee is, no longer an end branch.
  struct Limb {
    int bone, up;      // the node it leaves towards the tip
    bool tip;          // the chain's last bone
    int chain;         // which end chain
    size_t at = 0;     // the knee's place on the path from `up`, 0 for none
    double score = 0;  // over 1: a knee
  };
  std::vector<Limb> limbs;
  struct Chain {
    int root;            // the junction it leaves
    size_t first, bones; // its bones in `limbs`, tip first
    double length;
  };
  std::vector<Chain> chains;
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    if (!g.nodes[n].alive || g.degree(static_cast<int>(n)) != 1) continue;
    const size_t first = limbs.size();
    const int id = static_cast<int>(chains.size());
    int at = static_cast<int>(n), bone = g.at(at)[0], up = at;
    double length = 0;
    for (size_t steps = 0; steps < g.bones.size(); ++steps) {
      up = g.bones[bone].a == at ? g.bones[bone].b : g.bones[bone].a;
      if (up == static_cast<int>(n)) break; // a lone loop
      limbs.push_back({bone, up, at == static_cast<int>(n), id});
      length += Graph::length(g.bones[bone]);
      const auto next = g.at(up);
      if (next.size() != 2 || g.degree(up) != 2) break;
      bone = next[0] == bone ? next[1] : next[0], at = up;
    }
    chains.push_back({up, first, limbs.size() - first, length});
  }
  for (auto& l : limbs) {
    if (!g.bones[l.bone].alive || g.bones[l.bone].a == g.bones[l.bone].b) continue;
    const Graph::Bone b = g.from(l.bone, l.up);
    const size_t m = b.path.size();
    std::vector<double> arc(m, 0.0);
    for (size_t k = 1; k < m; ++k) arc[k] = arc[k - 1] + (b.path[k] - b.path[k - 1]).norm();
    std::vector<double> sorted_r;
    for (const double r : b.r)
      if (r > 0) sorted_r.push_back(r);
    if (sorted_r.size() < 6) continue;
    std::nth_element(sorted_r.begin(), sorted_r.begin() + sorted_r.size() / 2, sorted_r.end());
    const double median = sorted_r[sorted_r.size() / 2];
    // The limb starts where it leaves the body: the branch's first stretch, still as thick as the trunk it
    // comes out of, would give the strongest kink of all, at the body's edge, not at the knee.
    size_t lo = 0;
    while (lo + 1 < m && b.r[lo] > 1.3 * median) ++lo;
    // Least-squares line through (arc, r) over [from, to): slope and squared residual. The straight run to
    // the outline carries no thickness; with `cap`, neither do the points inside a rounded tip's cap
    // (within their own radius of the end), where the radius shrinks into the tip; on a bone above a
    // connection node, neither do the points inside that node's label circle, where r swells into the bend
    // (a longer stretch of it at one size of a drawing moved the best breakpoint from the knee to the wrist).
    const double ra = circle * g.nodes[b.a].r, rb = circle * g.nodes[b.b].r;
    auto fit = [&](size_t from, size_t to, double& slope, bool cap) {
      double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
      for (size_t k = from; k < to; ++k) {
        if (b.r[k] <= 0 || (cap && arc.back() - arc[k] < 1.2 * b.r[k]) || (!l.tip && arc.back() - arc[k] < rb))
          continue;
        n += 1, sx += arc[k], sy += b.r[k], sxx += arc[k] * arc[k], sxy += arc[k] * b.r[k], syy += b.r[k] * b.r[k];
      }
      if (n < 3 || n * sxx - sx * sx <= 0) return std::numeric_limits<double>::infinity();
      slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
      const double icpt = (sy - slope * sx) / n;
      return syy - 2 * slope * sxy - 2 * icpt * sy + slope * slope * sxx + 2 * slope * icpt * sx + n * icpt * icpt;
    };
    double best = INFINITY;
    size_t at = 0;
    for (size_t k = lo + 2; k + 2 < m; ++k) {
      const double own = circle * b.r[k];
      if (arc[k] < std::max(ra, own) || arc[k] - arc[lo] < own || arc.back() - arc[k] < std::max(rb, own)) continue;
      double s1 = 0, s2 = 0;
      const double e = fit(lo, k + 1, s1, false) + fit(k, m, s2, false);
      if (e < best) best = e, at = k;
    }
    l.at = at;
    // Above a fetlock or hock a kink is more often the thickness of a tail or a neck wavering, or where the
    // thigh leaves the body: a smooth descent whose measured kink swung by half its value from one size of
    // a drawing to another, while a bone's length for its thickness holds to a few percent.
    if (!l.tip) {
      l.score = arc.back() / (upper * median);
      continue;
    }
    // The kink's strength leaves the cap out: how deep the medial axis reaches into a cap depends on the
    // resolution, and its shrinking radius would read as the strongest kink of all (a knee in a tail or
    // an antler tine at one size only). Where the knee goes still uses every point.
    double s1 = 0, s2 = 0;
    const bool both = at > 0 && std::isfinite(fit(lo, at + 1, s1, true)) && std::isfinite(fit(at, m, s2, true));
    const double slopes = both ? std::abs(s1 - s2) : 0;
    l.score = std::max((arc.back() - arc[lo]) / (limb * median), slopes / kink);
  }
  // A pair of legs is one limb drawn twice, near and far: its bones decide together, on the mean of their
  // scores. One measure alone sits near its threshold on some limbs, and there a drawing at half or double
  // size got a knee on one side of it and not on the other. Siblings leave the same junction, have as
  // many bones and lengths within a factor of 1.5; each chain pairs with its closest such in length.
  std::vector<int> sibling(chains.size(), -1);
  std::vector<double> apart(chains.size(), std::log(1.5));
  for (size_t c = 0; c < chains.size(); ++c)
    for (size_t d = 0; d < chains.size(); ++d) {
      const double off = std::abs(std::log(chains[d].length / chains[c].length));
      if (d == c || chains[d].root != chains[c].root || chains[d].bones != chains[c].bones || off > apart[c]) continue;
      sibling[c] = static_cast<int>(d), apart[c] = off;
    }
  for (size_t i = 0; i < limbs.size(); ++i) {
    const Limb& l = limbs[i];
    if (l.at == 0 || !g.bones[l.bone].alive) continue;
    double mean = l.score;
    const auto own = static_cast<size_t>(l.chain);
    const int s = sibling[own];
    if (s >= 0 && sibling[static_cast<size_t>(s)] == l.chain) // the bone in the same place on the sibling
      mean = (l.score + limbs[chains[static_cast<size_t>(s)].first + i - chains[own].first].score) / 2;
    if (mean <= 1) continue;
    const Graph::Bone b = g.from(l.bone, l.up);
    g.bones[l.bone].alive = false;
    const int c = static_cast<int>(g.nodes.size());
    g.nodes.push_back({b.path[l.at], b.r[l.at], true});
    g.bones.push_back(
        {b.a, c, {b.path.begin(), b.path.begin() + l.at + 1}, {b.r.begin(), b.r.begin() + l.at + 1}, true});
    g.bones.push_back({c, b.b, {b.path.begin() + l.at, b.path.end()}, {b.r.begin() + l.at, b.r.end()}, true});
  }
}

// Holes closed by limbs that touch (a hind paw against a forepaw, two feet side by side, legs that cross):
// the skeleton would loop round them and lose the feet. Each hole over a 400th of the area is cut open to
// the outline by the shortest bridge (under 8 % of `size`) that starts in the hole's far end from the
// shape's centroid, where the limbs' ends meet (not where the legs leave the belly), and whose two ends
// are notches: the background there a wedge narrower than 120 degrees, as between two paws that touch (the
// straight side of a leg has 180; each arm 1.5 % of `size` or the bridge's length).
void cut_touching_limbs(cv::Mat& mask, double size) {
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask.clone(), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return;
  size_t outer = 0;
  for (size_t k = 0; k < contours.size(); ++k)
    if (hierarchy[k][3] < 0 && cv::contourArea(contours[k]) > cv::contourArea(contours[outer])) outer = k;
  const double area = cv::contourArea(contours[outer]);
  std::vector<size_t> holes;
  for (size_t k = 0; k < contours.size(); ++k)
    if (hierarchy[k][3] == static_cast<int>(outer) && cv::contourArea(contours[k]) >= area / 400) holes.push_back(k);
  if (holes.empty()) return;
  const cv::Moments moments = cv::moments(mask, true);
  const Eigen::Vector2d centre(moments.m10 / moments.m00, moments.m01 / moments.m00);
  const auto wedge = [&](const std::vector<cv::Point>& c, size_t i, int w) {
    const int n = static_cast<int>(c.size());
    const cv::Point p = c[i], a = c[static_cast<size_t>(((static_cast<int>(i) - w) % n + n) % n)],
                    b = c[(i + static_cast<size_t>(w)) % c.size()];
    const Eigen::Vector2d u(a.x - p.x, a.y - p.y), v(b.x - p.x, b.y - p.y);
    if (u.norm() < 1e-9 || v.norm() < 1e-9) return 180.0;
    const double angle = std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0)) * 180 / M_PI;
    // The background lies between the two arms when the chord joining them crosses it.
    const cv::Point m((a.x + b.x) / 2, (a.y + b.y) / 2);
    const bool out = m.x < 0 || m.y < 0 || m.x >= mask.cols || m.y >= mask.rows || mask.at<uchar>(m) == 0;
    return out ? angle : 360 - angle;
  };
  const auto point = [](const cv::Point& q) { return Eigen::Vector2d(q.x, q.y); };
  for (const size_t k : holes) {
    const auto &H = contours[k], &O = contours[outer];
    double far = 0;
    for (const auto& q : H) far = std::max(far, (point(q) - centre).norm());
    double best = 0.08 * size;
    cv::Point from, to;
    for (size_t i = 0; i < H.size(); i += 2) {
      if ((point(H[i]) - centre).norm() < 0.85 * far) continue;
      size_t j = 0;
      double d = INFINITY;
      for (size_t m = 0; m < O.size(); ++m) {
        const double e = (point(O[m]) - point(H[i])).norm();
        if (e < d) d = e, j = m;
      }
      if (d >= best) continue;
      const int w = std::max(3, static_cast<int>(std::lround(std::max(d, 0.015 * size))));
      if (wedge(H, i, w) < 120 && wedge(O, j, w) < 120) best = d, from = H[i], to = O[j];
    }
    if (best < 0.08 * size) cv::line(mask, from, to, cv::Scalar(0), 2);
  }
}

} // namespace

Skeleton skeleton_from_mask(const cv::Mat& input, const SkeletonOptions& o) {
  CV_Assert(input.type() == CV_8U);
  const cv::Rect box = cv::boundingRect(input);
  if (std::max(box.width, box.height) < 8)
    throw InputError("the shape is too small to have a skeleton (" + std::to_string(box.width) + " by " +
                     std::to_string(box.height) + " pixels)");
  // Work at one resolution whatever the drawing's: the character's longer side at o.resolution pixels,
  // with a margin, so half and double size give the same skeleton. Each axis is scaled by the exact
  // ratio of its pixel counts, so the sampling commutes with mirroring and quarter turns (a fixed factor
  // rounded the far edge one way in a drawing and the other in its mirror image), and coverage is
  // resampled as a fraction, in floating point, before it is cut at one half.
  const double scale = o.resolution / std::max(box.width, box.height);
  const int margin = 4;
  double top = 0;
  cv::minMaxLoc(input(box), nullptr, &top);
  cv::Mat crop, mask;
  cv::copyMakeBorder(top >= 255 ? input(box) : cv::Mat(input(box) > 0), crop, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  const cv::Size working(std::max(1, static_cast<int>(std::lround(crop.cols * scale))),
                         std::max(1, static_cast<int>(std::lround(crop.rows * scale))));
  const Eigen::Vector2d sxy(static_cast<double>(working.width) / crop.cols,
                            static_cast<double>(working.height) / crop.rows);
  cv::Mat fraction;
  crop.convertTo(fraction, CV_32F, 1.0 / 255);
  cv::resize(fraction, fraction, working, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::copyMakeBorder(fraction > 0.5f, mask, margin, margin, margin, margin, cv::BORDER_CONSTANT, 0);
  // Working pixel w maps back to input pixel (w - margin) / sxy - 1 + box corner.
  const Eigen::Vector2d shift(box.x - 1 - margin / sxy.x(), box.y - 1 - margin / sxy.y());
  const double size = o.resolution;
  cut_touching_limbs(mask, size);
  // The traced loops unsimplified: a simplification's result depends on where the trace starts, which
  // is not where it starts in the same drawing mirrored.
  const Outline outline = outline_from_mask(mask, 0);
  const double h = o.spacing * size;

  // Boundary samples, each loop partitioned at its convex curve-evolution corners.
  std::vector<Eigen::MatrixX2d> loops;
  std::vector<int> part;
  int parts = 0;
  for (size_t l = 0; l < outline.loops.size(); ++l) {
    const Eigen::MatrixX2d S = resample(outline.loops[l], h);
    if (S.rows() < 4) continue;
    std::vector<int> p(S.rows(), parts);
    if (l == 0) {
      const std::vector<int> kept =
          curve_evolution(S, std::min<int>(o.corners, static_cast<int>(S.rows())), o.relevance);
      const std::vector<bool> convex = convex_corners(S, kept, signed_area(S) > 0);
      std::vector<int> cuts;
      for (size_t k = 0; k < kept.size(); ++k)
        if (convex[k]) cuts.push_back(kept[k]);
      // Part k runs from convex corner k to the next; the samples before the first belong to the last.
      for (size_t k = 0; k < cuts.size(); ++k)
        for (int s = cuts[k]; s != cuts[(k + 1) % cuts.size()]; s = (s + 1) % static_cast<int>(S.rows()))
          p[s] = parts + static_cast<int>(k);
      parts += std::max<int>(1, static_cast<int>(cuts.size()));
    } else {
      ++parts; // a hole: one part, so no branch ends on it
    }
    loops.push_back(S);
    part.insert(part.end(), p.begin(), p.end());
  }
  Eigen::Index total = 0;
  for (const auto& S : loops) total += S.rows();
  Eigen::MatrixX2d samples(total, 2);
  Eigen::Index at = 0;
  for (const auto& S : loops) samples.middleRows(at, S.rows()) = S, at += S.rows();

  Graph g = chains(pruned_medial_axis(samples, part, mask));
  if (g.bones.empty()) throw InputError("the shape is too thin to have a skeleton");
  merge_duplicate_junctions(g, o);
  reach_outline(g, mask);
  merge_tip_clusters(g, mask, o.fork);
  prune_spurs(g, o);
  prune_by_area(g, mask.size(), o.area);
  split_at_bends(g, o.bend, o.circle);
  split_at_kinks(g, o.kink > 0 ? o.kink : INFINITY, o.limb > 0 ? o.limb : INFINITY, o.upper > 0 ? o.upper : INFINITY,
                 o.circle);

  // Back to the input's pixels.
  Skeleton s;
  std::map<int, int> id;
  auto back = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d { return p.cwiseQuotient(sxy) + shift; };
  for (size_t n = 0; n < g.nodes.size(); ++n)
    if (g.nodes[n].alive && g.degree(static_cast<int>(n)) > 0) {
      id[static_cast<int>(n)] = static_cast<int>(s.nodes.size());
      const Eigen::Vector2d p = back(g.nodes[n].p);
      s.nodes.push_back({static_cast<int>(s.nodes.size()), p.x(), p.y(), 'E', g.nodes[n].r / scale});
    }
  for (const auto& b : g.bones) {
    if (!b.alive) continue;
    Skeleton::Bone out;
    out.id = static_cast<int>(s.bones.size());
    out.from = id.at(b.a), out.to = id.at(b.b);
    out.path.resize(static_cast<Eigen::Index>(b.path.size()), 2);
    out.radius.resize(static_cast<Eigen::Index>(b.r.size()));
    for (size_t k = 0; k < b.path.size(); ++k) {
      out.path.row(static_cast<Eigen::Index>(k)) = back(b.path[k]).transpose();
      out.radius(static_cast<Eigen::Index>(k)) = b.r[k] / scale;
    }
    s.bones.push_back(out);
  }
  fuse_twin_nodes(s);
  label_by_circles(s, o.circle, h / scale);
  return s;
}

} // namespace retarget2d
