#include "retarget2d/io/skeleton_json.h"

#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/text_file.h"

#include <nlohmann/json.hpp>

namespace retarget2d {

std::string skeleton_to_json(const Skeleton& skeleton) {
  nlohmann::json nodes = nlohmann::json::array(), bones = nlohmann::json::array();
  for (const auto& n : skeleton.nodes)
    nodes.push_back({{"id", n.id}, {"x", n.x}, {"y", n.y}, {"label", std::string(1, n.label)}});
  for (const auto& b : skeleton.bones) {
    nlohmann::json path = nlohmann::json::array();
    for (Eigen::Index i = 0; i < b.path.rows(); ++i) path.push_back({b.path(i, 0), b.path(i, 1)});
    bones.push_back({{"id", b.id}, {"from", b.from}, {"to", b.to}, {"path", path}});
  }
  return nlohmann::json{{"format", "retarget2d.skeleton/1"}, {"nodes", nodes}, {"bones", bones}}.dump(1);
}

void write_skeleton(const Skeleton& skeleton, const std::string& path) {
  write_text(skeleton_to_json(skeleton), path);
}

} // namespace retarget2d
