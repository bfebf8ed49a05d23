#include "retarget2d/skeleton/skeleton.h"

#include <stdexcept>
#include <string>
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

double bone_length(const Skeleton::Bone& bone) {
  double len = 0;
  for (Eigen::Index i = 1; i < bone.path.rows(); ++i) len += (bone.path.row(i) - bone.path.row(i - 1)).norm();
  return len;
}

std::vector<int> bones_at(const Skeleton& skeleton, int id) {
  std::vector<int> out;
  for (size_t b = 0; b < skeleton.bones.size(); ++b)
    if (skeleton.bones[b].from == id || skeleton.bones[b].to == id) out.push_back(static_cast<int>(b));
  return out;
}

const Skeleton::Node& node(const Skeleton& skeleton, int id) {
  for (const auto& n : skeleton.nodes)
    if (n.id == id) return n;
  throw std::out_of_range("skeleton has no node " + std::to_string(id));
}

} // namespace retarget2d
