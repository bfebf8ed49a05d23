#include "scene.h"

#include <algorithm>
#include <map>

namespace retarget2d::viewer {
namespace {

const glm::vec4 kBone(0.1f, 0.55f, 0.15f, 1), kMatch(0.2f, 0.35f, 0.9f, 0.6f);

// The part of segment a-b inside `box` (Liang and Barsky's clip); false when none is.
bool clip(glm::vec2& a, glm::vec2& b, const glm::vec4& box) {
  float t0 = 0, t1 = 1;
  const glm::vec2 d = b - a;
  const float p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x - box.x, box.z - a.x, a.y - box.y, box.w - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const float t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const glm::vec2 from = a;
  a = from + t0 * d, b = from + t1 * d;
  return true;
}

// Node id -> screen position for the nodes in the placement's box (their marks), and the skeleton's bones
// as segments, clipped to it.
std::map<int, glm::vec2> place_nodes(const Skeleton& s, const Eigen::MatrixX2d& at, const Placement& p,
                                     bool bones, SceneOverlay& out) {
  std::map<int, glm::vec2> all, shown;
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const glm::vec2 q = p.at(at(static_cast<Eigen::Index>(i), 0), at(static_cast<Eigen::Index>(i), 1));
    all[s.nodes[i].id] = q;
    if (!inside(q, p.box)) continue;
    shown[s.nodes[i].id] = q;
    out.nodes.push_back({q, s.nodes[i].label});
  }
  if (bones)
    for (const auto& b : s.bones) {
      glm::vec2 from = all.at(b.from), to = all.at(b.to);
      if (!clip(from, to, p.box)) continue;
      out.lines.push_back({from, kBone});
      out.lines.push_back({to, kBone});
    }
  return shown;
}

} // namespace

Placement fit(const Eigen::Vector4d& box, const glm::vec4& view, const ViewState& state) {
  const double bw = std::max(box(2) - box(0), 1.0), bh = std::max(box(3) - box(1), 1.0);
  const float w = view.z - view.x, h = view.w - view.y;
  const auto s = static_cast<float>(0.9 * std::min(w / bw, h / bh)) * state.zoom;
  const glm::vec2 centre((box(0) + box(2)) / 2, (box(1) + box(3)) / 2);
  const glm::vec2 middle((view.x + view.z) / 2 + state.pan_x, (view.y + view.w) / 2 + state.pan_y);
  return {{s, s}, middle - centre * s, view};
}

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
