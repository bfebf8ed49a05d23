#include "retarget2d/skeleton/node_labels.h"

#include <algorithm>
#include <cmath>

namespace retarget2d {

double label_circle(const Skeleton::Node& node, double factor, double min_radius) {
  return std::max(min_radius, factor * node.radius);
}

void label_by_circles(Skeleton& skeleton, double factor, double min_radius) {
  for (auto& n : skeleton.nodes) {
    const Eigen::RowVector2d c(n.x, n.y);
    const double R = label_circle(n, factor, min_radius);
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
  const double R = label_circle(n, factor, min_radius);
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
