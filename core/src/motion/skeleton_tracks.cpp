#include "retarget2d/motion/skeleton_tracks.h"

#include <limits>

namespace retarget2d {

std::vector<Eigen::MatrixX2d> skeleton_tracks(const Mesh& base, const Eigen::VectorXi& parts,
                                              const std::vector<std::vector<Rigid2>>& motions,
                                              const std::vector<PartBorder>& borders,
                                              const CorrectedSkeleton& corrected) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(base, V0, F);
  const auto& nodes = corrected.skeleton.nodes;
  // Which part carries each node: the one whose face holds it (or the nearest face centroid, for a node a
  // hair outside the mesh), or the two parts of the joint it sits on.
  std::vector<std::pair<int, int>> carrier(nodes.size());
  for (size_t n = 0; n < nodes.size(); ++n) {
    if (corrected.joint[n] >= 0) {
      const PartBorder& b = borders[static_cast<size_t>(corrected.joint[n])];
      carrier[n] = {b.a, b.b};
      continue;
    }
    const Eigen::Vector2d p(nodes[n].x, nodes[n].y);
    int inside = -1, nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < F.rows() && inside < 0; ++f) {
      const Eigen::Vector2d a = V0.row(F(f, 0)), b = V0.row(F(f, 1)), c = V0.row(F(f, 2));
      auto side = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& w) {
        return (v - u).x() * (w - u).y() - (v - u).y() * (w - u).x();
      };
      const double s0 = side(a, b, p), s1 = side(b, c, p), s2 = side(c, a, p);
      if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) inside = static_cast<int>(f);
      const double d = ((a + b + c) / 3 - p).squaredNorm();
      if (d < best) best = d, nearest = static_cast<int>(f);
    }
    const int face = inside >= 0 ? inside : nearest;
    carrier[n] = {parts(face), parts(face)};
  }
  std::vector<Eigen::MatrixX2d> out;
  out.reserve(motions.size());
  for (const auto& motion : motions) {
    Eigen::MatrixX2d P(static_cast<Eigen::Index>(nodes.size()), 2);
    for (size_t n = 0; n < nodes.size(); ++n) {
      const Eigen::Vector2d p(nodes[n].x, nodes[n].y);
      const auto [a, b] = carrier[n];
      P.row(static_cast<Eigen::Index>(n)) =
          (0.5 * (motion[static_cast<size_t>(a)](p) + motion[static_cast<size_t>(b)](p))).transpose();
    }
    out.push_back(P);
  }
  return out;
}

} // namespace retarget2d
