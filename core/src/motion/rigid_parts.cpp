#include "retarget2d/motion/rigid_parts.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

namespace retarget2d {
namespace {

struct Sets {
  std::vector<int> up;
  explicit Sets(Eigen::Index n) : up(static_cast<size_t>(n)) { std::iota(up.begin(), up.end(), 0); }
  int find(int x) {
    while (up[static_cast<size_t>(x)] != x)
      x = up[static_cast<size_t>(x)] = up[static_cast<size_t>(up[static_cast<size_t>(x)])];
    return x;
  }
};

} // namespace

Eigen::VectorXi rigid_parts(const Eigen::VectorXd& area, const FaceEdges& edges, const Eigen::VectorXd& D,
                            const RigidPartsOptions& o) {
  const Eigen::Index nf = area.size(), ne = D.size();
  const double total = area.sum();
  // Non-zero: above round-off (faces that move rigidly together differ by 1e-30, not 0).
  std::vector<double> positive;
  const double noise = 1e-9 * (ne > 0 ? D.maxCoeff() : 0.0);
  for (Eigen::Index i = 0; i < ne; ++i)
    if (D(i) > noise) positive.push_back(D(i));
  double median = 1;
  if (!positive.empty()) {
    std::nth_element(positive.begin(), positive.begin() + static_cast<long>(positive.size() / 2), positive.end());
    median = positive[positive.size() / 2];
  }
  const double k = o.k * median;

  Sets sets(nf);
  std::vector<double> size(static_cast<size_t>(nf)), inside(static_cast<size_t>(nf), 0.0);
  for (Eigen::Index f = 0; f < nf; ++f) size[static_cast<size_t>(f)] = area(f) / total;
  std::vector<Eigen::Index> order(static_cast<size_t>(ne));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return D(a) < D(b); });
  for (const Eigen::Index i : order) {
    const int a = sets.find(edges.faces(i, 0)), b = sets.find(edges.faces(i, 1));
    if (a == b) continue;
    const auto ua = static_cast<size_t>(a), ub = static_cast<size_t>(b);
    if (D(i) > std::min(inside[ua] + k / size[ua], inside[ub] + k / size[ub])) continue;
    sets.up[ub] = a;
    size[ua] += size[ub];
    inside[ua] = std::max({inside[ua], inside[ub], D(i)});
  }

  // Small parts join the neighbour they share the longest border with, smallest first.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::pair<int, int>, double> border;
    for (Eigen::Index i = 0; i < ne; ++i) {
      const int a = sets.find(edges.faces(i, 0)), b = sets.find(edges.faces(i, 1));
      if (a != b) border[{a, b}] += edges.length(i), border[{b, a}] += edges.length(i);
    }
    int smallest = -1;
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int r = sets.find(static_cast<int>(f));
      if (size[static_cast<size_t>(r)] < o.min_area &&
          (smallest < 0 || size[static_cast<size_t>(r)] < size[static_cast<size_t>(smallest)]))
        smallest = r;
    }
    if (smallest < 0) break;
    int into = -1;
    double longest = 0;
    for (auto it = border.lower_bound({smallest, -1}); it != border.end() && it->first.first == smallest; ++it)
      if (it->second > longest) longest = it->second, into = it->first.second;
    if (into < 0) break; // an island: nothing to join
    sets.up[static_cast<size_t>(smallest)] = into;
    size[static_cast<size_t>(into)] += size[static_cast<size_t>(smallest)];
    changed = true;
  }

  // Number the parts by decreasing area.
  std::map<int, double> part_area;
  for (Eigen::Index f = 0; f < nf; ++f) part_area[sets.find(static_cast<int>(f))] += area(f);
  std::vector<std::pair<double, int>> by_area;
  for (const auto& [root, a] : part_area) by_area.emplace_back(-a, root);
  std::sort(by_area.begin(), by_area.end());
  std::map<int, int> id;
  for (size_t i = 0; i < by_area.size(); ++i) id[by_area[i].second] = static_cast<int>(i);
  Eigen::VectorXi parts(nf);
  for (Eigen::Index f = 0; f < nf; ++f) parts(f) = id[sets.find(static_cast<int>(f))];
  return parts;
}

} // namespace retarget2d
