#include "retarget2d/motion/part_motions.h"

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

std::vector<Rigid2> part_motions(const Eigen::MatrixX2d& V0, const std::vector<std::vector<int>>& members,
                                 const Eigen::MatrixX2d& frame) {
  const int P = static_cast<int>(members.size());
  std::vector<Rigid2> out(static_cast<size_t>(P));
  for (int p = 0; p < P; ++p) {
    const auto& m = members[static_cast<size_t>(p)];
    if (m.empty()) continue;
    Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
    for (const int v : m) a += V0.row(v).transpose(), b += frame.row(v).transpose();
    a /= static_cast<double>(m.size()), b /= static_cast<double>(m.size());
    Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
    for (const int v : m) H += (V0.row(v).transpose() - a) * (frame.row(v).transpose() - b).transpose();
    // In 2D the best rotation is the angle of (H00 + H11, H01 - H10).
    const double angle = std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));
    Rigid2& r = out[static_cast<size_t>(p)];
    r.R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    r.t = b - r.R * a;
  }
  return out;
}

} // namespace retarget2d
