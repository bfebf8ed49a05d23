#include "retarget2d/mesh/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace retarget2d {

MeshQuality mesh_quality(const Mesh& mesh, double min_angle) {
  MeshQuality q;
  q.vertices = static_cast<int>(mesh.n_vertices());
  q.triangles = static_cast<int>(mesh.n_faces());
  q.smallest_angle = 180;
  for (const auto f : mesh.faces()) {
    Eigen::Vector2d p[3];
    int k = 0;
    for (const auto v : mesh.fv_range(f)) p[k++] = {mesh.point(v)[0], mesh.point(v)[1]};
    const double a2 = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    q.area += 0.5 * a2;
    if (a2 <= 0) ++q.inverted;
    double smallest = 180;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
      const double angle = std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) * 180.0 / M_PI;
      smallest = std::min(smallest, angle);
    }
    q.smallest_angle = std::min(q.smallest_angle, smallest);
    if (smallest < min_angle - 1e-6) ++q.below_min_angle;
  }
  if (q.triangles == 0) q.smallest_angle = 0;

  std::vector<int> component(mesh.n_faces(), -1);
  for (const auto seed : mesh.faces()) {
    if (component[seed.idx()] >= 0) continue;
    std::vector<Mesh::FaceHandle> stack{seed};
    component[seed.idx()] = q.components;
    while (!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for (const auto g : mesh.ff_range(f))
        if (component[g.idx()] < 0) component[g.idx()] = q.components, stack.push_back(g);
    }
    ++q.components;
  }

  std::vector<char> seen(mesh.n_halfedges(), 0);
  for (const auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    ++q.boundary_loops;
    for (auto g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) seen[g.idx()] = 1;
  }
  q.holes = std::max(0, q.boundary_loops - q.components);
  for (const auto v : mesh.vertices()) q.manifold = q.manifold && mesh.is_manifold(v);
  return q;
}

} // namespace retarget2d
