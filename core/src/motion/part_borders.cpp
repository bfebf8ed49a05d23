#include "retarget2d/motion/part_borders.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

namespace retarget2d {
namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

} // namespace

// The hinge of part b against part a and how well it holds.
void hinge(PartBorder& r, const std::vector<std::vector<Rigid2>>& motions) {
  // (R_a - R_b) p = t_b - t_a per frame; (R_a - R_b)^T (R_a - R_b) = 4 sin^2(theta / 2) I, so the normal
  // equations are a scalar times p.
  double weight = 0;
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  double lo = 0, hi = 0; // the relative angle's range over the frames, the base pose's 0 included
  for (const auto& m : motions) {
    const Rigid2 &A = m[static_cast<size_t>(r.a)], &B = m[static_cast<size_t>(r.b)];
    const Eigen::Matrix2d D = A.R - B.R;
    weight += (D.transpose() * D)(0, 0);
    rhs += D.transpose() * (B.t - A.t);
    const Eigen::Matrix2d rel = A.R.transpose() * B.R;
    const double angle = std::atan2(rel(1, 0), rel(0, 0)) * 180 / M_PI;
    lo = std::min(lo, angle), hi = std::max(hi, angle);
  }
  r.turn = hi - lo;
  if (weight <= 0) return;
  const Eigen::Vector2d p = rhs / weight;
  double sum = 0;
  for (const auto& m : motions) sum += (m[static_cast<size_t>(r.a)](p) - m[static_cast<size_t>(r.b)](p)).squaredNorm();
  r.point = p;
  r.slip = std::sqrt(sum / static_cast<double>(motions.size()));
}

std::vector<PartBorder> part_borders(const Mesh& mesh, const FaceEdges& edges, const Eigen::VectorXi& parts,
                                     const std::vector<std::vector<Rigid2>>& motions, const PartBordersOptions& o) {
  auto point = [&](int v) {
    const auto p = mesh.point(mesh.vertex_handle(static_cast<unsigned>(v)));
    return Eigen::Vector2d(p[0], p[1]);
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> outline;
  for (const auto eh : mesh.edges())
    if (eh.is_boundary()) outline.emplace_back(point(eh.v0().idx()), point(eh.v1().idx()));

  // Border edges, grouped by the pair of parts and then into runs that share vertices.
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> by_pair;
  for (Eigen::Index i = 0; i < edges.faces.rows(); ++i) {
    const int a = parts(edges.faces(i, 0)), b = parts(edges.faces(i, 1));
    if (a != b) by_pair[{std::min(a, b), std::max(a, b)}].push_back(i);
  }
  std::vector<PartBorder> out;
  for (const auto& [pair, list] : by_pair) {
    std::map<int, int> up; // union-find over the run's vertices
    std::function<int(int)> find = [&](int x) {
      auto it = up.find(x);
      if (it == up.end()) return up[x] = x;
      return it->second == x ? x : it->second = find(it->second);
    };
    for (const Eigen::Index i : list) up[find(edges.ends(i, 0))] = find(edges.ends(i, 1));
    std::map<int, PartBorder> runs;
    for (const Eigen::Index i : list) {
      PartBorder& r = runs[find(edges.ends(i, 0))];
      const double len = edges.length(i);
      r.a = pair.first, r.b = pair.second;
      r.middle += len * (point(edges.ends(i, 0)) + point(edges.ends(i, 1))) / 2;
      r.length += len;
      r.edges.push_back(i);
    }
    for (auto& [root, r] : runs) {
      if (r.length <= 0) continue;
      r.middle /= r.length;
      r.segments.resize(static_cast<Eigen::Index>(r.edges.size()), 4);
      for (size_t k = 0; k < r.edges.size(); ++k)
        r.segments.row(static_cast<Eigen::Index>(k)) << point(edges.ends(r.edges[k], 0)).transpose(),
            point(edges.ends(r.edges[k], 1)).transpose();
      double d = std::numeric_limits<double>::infinity();
      for (const auto& [p, q] : outline) d = std::min(d, distance_to_segment(r.middle, p, q));
      r.thickness = 2 * d;
      r.point = r.middle;
      hinge(r, motions);
      // A joint cuts across a limb (about one thickness long) and the two parts turn about a point that stays
      // roughly put; or, whatever the border's length, they turn about a point that stays put closely (a
      // near leg drawn over the body, hinged at the shoulder inside it).
      const bool turns = r.turn >= o.turn && (r.point - r.middle).norm() <= o.reach * r.thickness;
      const bool cut = r.length <= o.seam * r.thickness && turns && r.slip <= o.loose * r.thickness;
      const bool hinged = turns && r.slip <= o.slip * r.thickness &&
                          (r.length <= o.seam * r.thickness || r.turn >= o.seam_turn);
      r.joint = cut || hinged;
      if (!turns || r.slip > o.loose * r.thickness) r.point = r.middle;
      out.push_back(r);
    }
  }
  return out;
}

} // namespace retarget2d
