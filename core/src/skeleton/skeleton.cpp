#include "retarget2d/skeleton/skeleton.h"

#include <unordered_map>

namespace retarget2d {

void label_by_degree(Skeleton& skeleton) {
  std::unordered_map<int, int> degree;
  for (const auto& b : skeleton.bones) ++degree[b.from], ++degree[b.to];
  for (auto& n : skeleton.nodes) {
    const int d = degree[n.id];
    n.label = d > 2 ? 'A' : d == 2 ? 'C' : 'E';
  }
}

} // namespace retarget2d
