#include "retarget2d/skeleton/skeleton.h"

#include <algorithm>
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

int split_bone(Skeleton& skeleton, size_t bone, Eigen::Index at, const Eigen::Vector2d& q, double radius) {
  Skeleton::Node c{0, q.x(), q.y(), 'C', radius};
  for (const auto& n : skeleton.nodes) c.id = std::max(c.id, n.id + 1);
  const Skeleton::Bone old = skeleton.bones[bone];
  const Eigen::Index P = old.path.rows();
  Skeleton::Bone first = old, second = old;
  first.to = c.id, second.from = c.id;
  first.path = old.path.topRows(at + 1), second.path = old.path.bottomRows(P - at);
  first.path.row(at) = q.transpose();
  second.path.row(0) = q.transpose();
  if (old.radius.size() == P) first.radius = old.radius.head(at + 1), second.radius = old.radius.tail(P - at);
  for (const auto& b : skeleton.bones) second.id = std::max(second.id, b.id + 1);
  skeleton.nodes.push_back(c);
  skeleton.bones[bone] = first;
  skeleton.bones.push_back(second);
  return c.id;
}

} // namespace retarget2d
