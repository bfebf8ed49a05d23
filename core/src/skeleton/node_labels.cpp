#include "retarget2d/skeleton/node_labels.h"

#include <algorithm>
#include <cmath>

namespace retarget2d {

double label_circle(const Skeleton& skeleton, const Skeleton::Node& node, double factor, double min_radius) {
  // Never wider than half the shortest bone at the node, so a wide junction with short branches (a head
  // with its ears) still sees each of them leave.
  double shortest = INFINITY;
  for (const int b : bones_at(skeleton, node.id)) shortest = std::min(shortest, bone_length(skeleton.bones[b]));
  return std::max(min_radius, std::min(factor * node.radius, 0.5 * shortest));
}

void label_by_circles(Skeleton& skeleton, double factor, double min_radius) {
  for (auto& n : skeleton.nodes) {
    const Eigen::RowVector2d c(n.x, n.y);
    const double R = label_circle(skeleton, n, factor, min_radius);
    int crossings = 0;
    for (const auto& b : skeleton.bones)
      for (Eigen::Index i = 1; i < b.path.rows(); ++i) {
        const bool in0 = (b.path.row(i - 1) - c).norm() < R, in1 = (b.path.row(i) - c).norm() < R;
        crossings += in0 != in1;
      }
    n.label = crossings > 2 ? 'A' : crossings == 2 ? 'C' : 'E';
  }
}

std::vector<double> leaving_angles(const Skeleton& skeleton, int id, double factor, double min_radius) {
  const Skeleton::Node& n = node(skeleton, id);
  const Eigen::RowVector2d c(n.x, n.y);
  const double R = label_circle(skeleton, n, factor, min_radius);
  std::vector<double> angles;
  for (const int bi : bones_at(skeleton, id)) {
    const auto& b = skeleton.bones[bi];
    const Eigen::Index m = b.path.rows();
    // Walk the path away from this node until it leaves the circle.
    Eigen::RowVector2d p = b.from == id ? b.path.row(m - 1) : b.path.row(0);
    for (Eigen::Index k = 1; k < m; ++k) {
      const Eigen::RowVector2d q = b.path.row(b.from == id ? k : m - 1 - k);
      if ((q - c).norm() >= R) {
        p = q;
        break;
      }
    }
    const double a = std::atan2(p.y() - c.y(), p.x() - c.x()) * 180 / M_PI;
    angles.push_back(a < 0 ? a + 360 : a);
  }
  return angles;
}

} // namespace retarget2d
