#include "retarget2d/skeleton/curve_evolution.h"

#include <cmath>
#include <queue>
#include <stdexcept>

namespace retarget2d {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

} // namespace

std::vector<int> curve_evolution(const Eigen::MatrixX2d& P, int vertices, double max_relevance) {
  const int n = static_cast<int>(P.rows());
  if (vertices < 3) throw std::invalid_argument("curve_evolution: keep at least 3 vertices");
  std::vector<int> prev(n), next(n), stamp(n, 0);
  for (int i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  double perimeter = 0;
  for (int i = 0; i < n; ++i) perimeter += (P.row(next[i]) - P.row(i)).norm();
  if (perimeter <= 0) throw std::invalid_argument("curve_evolution: a polygon without length");
  auto relevance = [&](int i) {
    const Eigen::Vector2d a = (P.row(i) - P.row(prev[i])).transpose(), b = (P.row(next[i]) - P.row(i)).transpose();
    const double l1 = a.norm() / perimeter, l2 = b.norm() / perimeter;
    if (l1 + l2 <= 0) return 0.0;
    const double beta = std::abs(std::atan2(cross(a, b), a.dot(b)));
    return beta * l1 * l2 / (l1 + l2);
  };
  // Ties go to the vertex farther from the centroid, not to the lower index: the same outline mirrored
  // runs the other way round, and its samples' relevances agree with the original's only to rounding, so
  // both are compared on a grid of 2^-40 first.
  const Eigen::RowVector2d centre = P.colwise().mean();
  auto key = [](double x) { return std::round(std::ldexp(x, 40)); };
  using Entry = std::tuple<double, double, int, int>; // relevance, -distance from the centre, vertex, stamp
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto push = [&](int i, int stamp) {
    heap.emplace(key(relevance(i)), -key((P.row(i) - centre).squaredNorm() / (perimeter * perimeter)), i, stamp);
  };
  for (int i = 0; i < n; ++i) push(i, 0);
  std::vector<bool> removed(n, false);
  for (int left = n; left > vertices && !heap.empty();) {
    const auto [k, far, i, s] = heap.top();
    heap.pop();
    if (removed[i] || s != stamp[i]) continue; // stale: its neighbours changed since
    if (max_relevance > 0 && std::ldexp(k, -40) > max_relevance) break;
    removed[i] = true, --left;
    const int a = prev[i], b = next[i];
    next[a] = b, prev[b] = a;
    for (const int j : {a, b}) push(j, ++stamp[j]);
  }
  std::vector<int> kept;
  for (int i = 0; i < n; ++i)
    if (!removed[i]) kept.push_back(i);
  return kept;
}

std::vector<bool> convex_corners(const Eigen::MatrixX2d& P, const std::vector<int>& kept, bool ccw) {
  const size_t m = kept.size();
  std::vector<bool> convex(m);
  for (size_t i = 0; i < m; ++i) {
    const Eigen::Vector2d a = P.row(kept[(i + m - 1) % m]).transpose(), b = P.row(kept[i]).transpose(),
                          c = P.row(kept[(i + 1) % m]).transpose();
    const double turn = cross(b - a, c - b);
    convex[i] = ccw ? turn > 0 : turn < 0;
  }
  return convex;
}

} // namespace retarget2d
