#include "retarget2d/motion/hinged_parts.h"

#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/face_locator.h"
#include "retarget2d/motion/part_motions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace retarget2d {

Eigen::VectorXi hinged_parts(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& parts,
                             const std::vector<Eigen::MatrixX2d>& frames, const std::vector<bool>& used,
                             const Skeleton& skeleton, const HingedPartsOptions& o) {
  Eigen::VectorXi out = parts;
  if (F.rows() == 0) return out;
  const Eigen::VectorXd area = signed_areas(V0, F).cwiseAbs();
  const double total = area.sum();
  Eigen::MatrixX2d centroid(F.rows(), 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    centroid.row(f) = (V0.row(F(f, 0)) + V0.row(F(f, 1)) + V0.row(F(f, 2))) / 3;
  const FaceLocator locator(V0, F);
  const int P = parts.size() > 0 ? parts.maxCoeff() + 1 : 0;

  // The parts that hold a junction node: only those are tried.
  std::vector<bool> tried(static_cast<size_t>(P), false);
  for (const auto& n : skeleton.nodes) {
    const auto hit = locator.locate(Eigen::Vector2d(n.x, n.y));
    if (n.label == 'A' && hit.face >= 0) tried[static_cast<size_t>(parts(hit.face))] = true;
  }

  // The cut lines: each interior path point of each bone inside the mesh, normal to the bone there.
  struct Line {
    Eigen::Vector2d at, normal;
    int face;
    double radius;
  };
  std::vector<Line> lines;
  for (const auto& bone : skeleton.bones)
    for (Eigen::Index k = 1; k + 1 < bone.path.rows(); ++k) {
      const Eigen::Vector2d at = bone.path.row(k).transpose();
      const Eigen::Vector2d along = (bone.path.row(k + 1) - bone.path.row(k - 1)).transpose();
      const auto hit = locator.locate(at);
      const double r = bone.radius.size() == bone.path.rows() ? bone.radius(k) : 0;
      if (along.norm() > 0 && hit.face >= 0 && hit.distance == 0)
        lines.push_back({at, along.normalized(), hit.face, r});
    }

  std::vector<size_t> frames_used;
  for (size_t t = 0; t < frames.size(); ++t)
    if (used[t]) frames_used.push_back(t);
  const std::vector<std::vector<int>> members = part_vertices(F, parts, V0.rows());
  std::vector<std::vector<Eigen::Index>> faces(static_cast<size_t>(P));
  std::vector<double> part_areas(static_cast<size_t>(P), 0.0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    faces[static_cast<size_t>(parts(f))].push_back(f);
    part_areas[static_cast<size_t>(parts(f))] += area(f);
  }
  int next = P;
  for (int p = 0; p < P; ++p) {
    if (!tried[static_cast<size_t>(p)]) continue;
    const auto& mine = faces[static_cast<size_t>(p)];
    const auto& vertices = members[static_cast<size_t>(p)];
    const double part_area = part_areas[static_cast<size_t>(p)];
    std::vector<RigidSums> whole(frames_used.size());
    double residual = 0;
    for (size_t t = 0; t < frames_used.size(); ++t) {
      for (const int v : vertices) whole[t].add(V0.row(v).transpose(), frames[frames_used[t]].row(v).transpose());
      residual += whole[t].residual();
    }
    if (residual <= 0) continue;

    double best = o.gain;
    const Line* cut = nullptr;
    Eigen::Vector2d last = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    for (const Line& line : lines) {
      // Cuts 0.15 of the bone's radius apart: trying every path point found the same cuts on the project's
      // motions in 2.5 times the time at 100k triangles; a quarter of the radius missed a shoulder.
      if (parts(line.face) != p || (line.at - last).norm() < 0.15 * line.radius) continue;
      last = line.at;
      double area1 = 0;
      for (const auto f : mine)
        if ((centroid.row(f).transpose() - line.at).dot(line.normal) > 0) area1 += area(f);
      const double smallest = std::max(o.min_area * total, o.piece * line.radius * line.radius);
      if (area1 < smallest || part_area - area1 < smallest) continue;
      std::vector<int> side;
      for (const int v : vertices)
        if ((V0.row(v).transpose() - line.at).dot(line.normal) > 0) side.push_back(v);
      double split = 0, lo = 0, hi = 0; // the halves' relative angle over the frames, the base pose's 0 included
      for (size_t t = 0; t < frames_used.size(); ++t) {
        RigidSums one;
        for (const int v : side) one.add(V0.row(v).transpose(), frames[frames_used[t]].row(v).transpose());
        const RigidSums rest = whole[t] - one;
        split += rest.residual() + one.residual();
        const double angle = std::remainder(rest.angle() - one.angle(), 2 * M_PI);
        lo = std::min(lo, angle), hi = std::max(hi, angle);
      }
      const double gain = 1 - split / residual;
      if ((hi - lo) * 180 / M_PI >= o.turn && gain > best) best = gain, cut = &line;
    }
    if (!cut) continue;
    for (const auto f : mine)
      if ((centroid.row(f).transpose() - cut->at).dot(cut->normal) > 0) out(f) = next;
    ++next;
  }
  return out;
}

} // namespace retarget2d
