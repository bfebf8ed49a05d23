#include "scene.h"

#include <map>

namespace retarget2d::viewer {
namespace {

const glm::vec4 kBone(0.1f, 0.55f, 0.15f, 1), kMatch(0.2f, 0.35f, 0.9f, 0.6f);

// Node id -> screen position, and the skeleton's bones as segments between them.
std::map<int, glm::vec2> place_nodes(const Skeleton& s, const Eigen::MatrixX2d& at, const Placement& p,
                                     bool bones, SceneOverlay& out) {
  std::map<int, glm::vec2> by_id;
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const glm::vec2 q = p.at(at(static_cast<Eigen::Index>(i), 0), at(static_cast<Eigen::Index>(i), 1));
    by_id[s.nodes[i].id] = q;
    out.nodes.push_back({q, s.nodes[i].label});
  }
  if (bones)
    for (const auto& b : s.bones) {
      out.lines.push_back({by_id.at(b.from), kBone});
      out.lines.push_back({by_id.at(b.to), kBone});
    }
  return by_id;
}

} // namespace

SceneOverlay scene_overlay(const Session& session, const ViewState& state, const Placement& reference,
                           const Placement& target) {
  SceneOverlay out;
  if (session.shown_frame() < 0 || (!state.skeletons && !state.labels && !state.matches)) return out;
  const Retargeter& rt = session.retargeter();
  const auto t = static_cast<size_t>(session.shown_frame());
  const std::map<int, glm::vec2> to =
      place_nodes(rt.transfer_skeleton(), session.shown().nodes, target, state.skeletons, out);
  if (state.reference) {
    const std::map<int, glm::vec2> from =
        place_nodes(rt.joints().corrected.skeleton, rt.joints().tracks.at(t), reference, state.skeletons, out);
    if (state.matches)
      for (const auto& pair : rt.match().pairs) {
        const auto a = from.find(pair.reference), b = to.find(pair.target);
        if (a == from.end() || b == to.end()) continue;
        out.lines.push_back({a->second, kMatch});
        out.lines.push_back({b->second, kMatch});
      }
  }
  if (!state.labels) out.nodes.clear();
  return out;
}

} // namespace retarget2d::viewer
