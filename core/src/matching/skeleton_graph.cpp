#include "retarget2d/matching/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace retarget2d {

SkeletonGraph::SkeletonGraph(const Skeleton& s) : next(s.nodes.size()), bone_r(s.bones.size(), 0.0) {
  for (size_t n = 0; n < s.nodes.size(); ++n) index[s.nodes[n].id] = static_cast<int>(n);
  for (size_t b = 0; b < s.bones.size(); ++b) {
    const auto& bone = s.bones[b];
    const int a = index.at(bone.from), c = index.at(bone.to);
    const double len = std::max(bone_length(bone), 1e-9);
    next[static_cast<size_t>(a)].push_back({c, static_cast<int>(b), len});
    next[static_cast<size_t>(c)].push_back({a, static_cast<int>(b), len});
    bone_r[b] = bone.radius.size() > 0
                    ? bone.radius.mean()
                    : 0.5 * (s.nodes[static_cast<size_t>(a)].radius + s.nodes[static_cast<size_t>(c)].radius);
    longest = std::max(longest, len);
  }
}

void SkeletonGraph::paths(int from, std::vector<double>& dist, std::vector<int>& prev,
                          const std::vector<bool>* allowed) const {
  dist.assign(next.size(), std::numeric_limits<double>::infinity());
  prev.assign(next.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[static_cast<size_t>(from)] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    const auto [d, n] = queue.top();
    queue.pop();
    if (d > dist[static_cast<size_t>(n)]) continue;
    for (const Link& l : next[static_cast<size_t>(n)]) {
      if (allowed && !(*allowed)[static_cast<size_t>(l.to)]) continue;
      if (d + l.length < dist[static_cast<size_t>(l.to)]) {
        dist[static_cast<size_t>(l.to)] = d + l.length, prev[static_cast<size_t>(l.to)] = n;
        queue.push({d + l.length, l.to});
      }
    }
  }
}

std::vector<int> SkeletonGraph::path_to(int from, const std::vector<bool>& goal) const {
  std::vector<double> dist;
  std::vector<int> prev;
  paths(from, dist, prev);
  int best = -1;
  for (size_t n = 0; n < next.size(); ++n)
    if (goal[n] && static_cast<int>(n) != from && std::isfinite(dist[n]) &&
        (best < 0 || dist[n] < dist[static_cast<size_t>(best)]))
      best = static_cast<int>(n);
  if (best < 0) return {from};
  std::vector<int> path;
  for (int k = best; k != -1; k = prev[static_cast<size_t>(k)]) path.push_back(k);
  std::reverse(path.begin(), path.end());
  return path;
}

double angles_agreeing(std::vector<double> a, std::vector<double> b, double tolerance) {
  if (a.empty()) return b.empty() ? 1.0 : 0.0;
  const double lines = static_cast<double>(a.size());
  auto gap = [](double x, double y) {
    const double d = std::fmod(std::abs(x - y), 360.0);
    return std::min(d, 360 - d);
  };
  int agree = 0;
  while (!a.empty() && !b.empty()) {
    double best = INFINITY;
    size_t i = 0, j = 0;
    for (size_t x = 0; x < a.size(); ++x)
      for (size_t y = 0; y < b.size(); ++y)
        if (gap(a[x], b[y]) < best) best = gap(a[x], b[y]), i = x, j = y;
    if (best >= tolerance) break;
    ++agree;
    a.erase(a.begin() + static_cast<long>(i)), b.erase(b.begin() + static_cast<long>(j));
  }
  return agree / lines;
}

} // namespace retarget2d
