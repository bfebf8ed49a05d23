#include "retarget2d/transfer/triangle_bones.h"

#include "retarget2d/mesh/face_locator.h"

#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace retarget2d {

TriangleBones triangle_bones(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Skeleton& skeleton) {
  const Eigen::Index nf = F.rows();
  TriangleBones out;
  out.bone = Eigen::VectorXi::Constant(nf, -1);
  out.along = Eigen::VectorXd::Zero(nf);
  out.across = Eigen::VectorXd::Zero(nf);
  out.distance = Eigen::VectorXd::Constant(nf, std::numeric_limits<double>::infinity());
  Eigen::MatrixX2d C(nf, 2);
  for (Eigen::Index f = 0; f < nf; ++f) C.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;

  // Face adjacency through shared edges.
  std::vector<std::vector<int>> next(static_cast<size_t>(nf));
  std::map<std::pair<int, int>, int> open;
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(F(f, k), F(f, (k + 1) % 3)), b = std::max(F(f, k), F(f, (k + 1) % 3));
      const auto [it, fresh] = open.emplace(std::make_pair(a, b), static_cast<int>(f));
      if (fresh) continue;
      next[static_cast<size_t>(f)].push_back(it->second);
      next[static_cast<size_t>(it->second)].push_back(static_cast<int>(f));
    }

  // Multi-source Dijkstra from every path point's face; each face keeps the path point it was reached from.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::vector<std::pair<int, int>> origin(static_cast<size_t>(nf), {-1, 0}); // (bone, point)
  const FaceLocator locator(V, F);
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const auto& path = skeleton.bones[b].path;
    for (Eigen::Index p = 0; p < path.rows(); ++p) {
      const int f = locator.locate(path.row(p).transpose()).face;
      if (f < 0) continue;
      const double d = (C.row(f) - path.row(p)).norm();
      if (d < out.distance(f)) {
        out.distance(f) = d;
        origin[static_cast<size_t>(f)] = {static_cast<int>(b), static_cast<int>(p)};
        queue.emplace(d, f);
      }
    }
  }
  while (!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if (d > out.distance(f)) continue;
    for (const int g : next[static_cast<size_t>(f)]) {
      const double dg = d + (C.row(g) - C.row(f)).norm();
      if (dg < out.distance(g)) {
        out.distance(g) = dg;
        origin[static_cast<size_t>(g)] = origin[static_cast<size_t>(f)];
        queue.emplace(dg, g);
      }
    }
  }

  // Arc length from each bone's `from` node to each of its path points.
  std::vector<std::vector<double>> arc(skeleton.bones.size());
  for (size_t b = 0; b < skeleton.bones.size(); ++b) {
    const auto& path = skeleton.bones[b].path;
    arc[b].assign(static_cast<size_t>(path.rows()), 0.0);
    for (Eigen::Index i = 1; i < path.rows(); ++i)
      arc[b][static_cast<size_t>(i)] = arc[b][static_cast<size_t>(i - 1)] + (path.row(i) - path.row(i - 1)).norm();
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    const auto [b, p] = origin[static_cast<size_t>(f)];
    if (b < 0) continue;
    const Skeleton::Bone& bone = skeleton.bones[static_cast<size_t>(b)];
    const auto& path = bone.path;
    const double along = arc[static_cast<size_t>(b)][static_cast<size_t>(p)];
    const Eigen::Index i0 = std::max<Eigen::Index>(p - 1, 0), i1 = std::min<Eigen::Index>(p + 1, path.rows() - 1);
    Eigen::Vector2d tangent = (path.row(i1) - path.row(i0)).transpose();
    if (tangent.norm() > 0) tangent.normalize();
    const Eigen::Vector2d off = (C.row(f) - path.row(p)).transpose();
    // Left of the direction of travel on screen (y down): the normal (t.y, -t.x).
    const double left = off.x() * tangent.y() - off.y() * tangent.x();
    double r = bone.radius.size() > p ? bone.radius(p) : 0;
    if (r <= 0) r = std::max(off.norm(), 1e-9);
    out.bone(f) = b;
    out.along(f) = along;
    out.across(f) = left / r;
  }
  return out;
}

} // namespace retarget2d
