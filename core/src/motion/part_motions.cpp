#include "retarget2d/motion/part_motions.h"

#include <algorithm>
#include <cmath>

namespace retarget2d {

std::vector<std::vector<int>> part_vertices(const Eigen::MatrixX3i& F, const Eigen::VectorXi& parts,
                                            Eigen::Index vertices) {
  const int P = parts.size() > 0 ? parts.maxCoeff() + 1 : 0;
  std::vector<std::vector<int>> members(static_cast<size_t>(P));
  std::vector<std::vector<bool>> in(static_cast<size_t>(P), std::vector<bool>(static_cast<size_t>(vertices), false));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto p = static_cast<size_t>(parts(f));
      const auto v = static_cast<size_t>(F(f, k));
      if (!in[p][v]) in[p][v] = true, members[p].push_back(F(f, k));
    }
  return members;
}

double RigidSums::angle() const {
  if (n <= 0) return 0;
  const Eigen::Matrix2d H = xy - x * y.transpose() / n;
  // In 2D the best rotation is the angle of (H00 + H11, H01 - H10).
  return std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));
}

Rigid2 RigidSums::motion() const {
  Rigid2 r;
  if (n <= 0) return r;
  const double a = angle();
  r.R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  r.t = (y - r.R * x) / n;
  return r;
}

double RigidSums::residual() const {
  if (n <= 0) return 0;
  const Eigen::Matrix2d H = xy - x * y.transpose() / n;
  const double spread = xx - x.squaredNorm() / n + yy - y.squaredNorm() / n;
  return std::max(0.0, spread - 2 * std::hypot(H(0, 0) + H(1, 1), H(0, 1) - H(1, 0)));
}

std::vector<Rigid2> part_motions(const Eigen::MatrixX2d& V0, const std::vector<std::vector<int>>& members,
                                 const Eigen::MatrixX2d& frame) {
  std::vector<Rigid2> out;
  out.reserve(members.size());
  for (const auto& m : members) {
    RigidSums s;
    for (const int v : m) s.add(V0.row(v).transpose(), frame.row(v).transpose());
    out.push_back(s.motion());
  }
  return out;
}

} // namespace retarget2d
