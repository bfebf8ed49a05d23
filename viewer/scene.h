#pragma once
// What the viewer draws over the two characters in a frame, in screen pixels: both skeletons' bones, the
// correspondence lines between matched nodes, and the nodes with their A/C/E labels. Display only: the
// positions come from the session (the reference's tracked nodes, the transfer's chained nodes).
#include "session.h"

#include <glm/glm.hpp>

#include <vector>

namespace retarget2d::viewer {

struct LineVertex {
  glm::vec2 position; // screen pixels
  glm::vec4 colour;   // RGBA, 0 to 1
};

// Whether screen point q lies in `box` (x0, y0, x1, y1).
inline bool inside(glm::vec2 q, const glm::vec4& box) {
  return q.x >= box.x && q.y >= box.y && q.x <= box.z && q.y <= box.w;
}

// Where a character goes on the screen: its pixel p at p * scale + offset, within `box` (x0, y0, x1, y1 in
// screen pixels), to which its mesh, its bones and its marks are clipped (zoomed in, each stays in its half).
struct Placement {
  glm::vec2 scale{1, 1}, offset{0, 0};
  glm::vec4 box{-1e30f, -1e30f, 1e30f, 1e30f};
  glm::vec2 at(double x, double y) const { return glm::vec2(x, y) * scale + offset; }
};

// A character's box (its pixels, x0 y0 x1 y1) fitted into the screen box `view` (x0 y0 x1 y1), centred with a
// margin, then zoomed about the view's middle and panned as `state` says; clipped to the view.
Placement fit(const Eigen::Vector4d& box, const glm::vec4& view, const ViewState& state);

struct NodeMark {
  glm::vec2 at; // screen pixels
  char label;   // 'A', 'C' or 'E'
};

struct SceneOverlay {
  std::vector<LineVertex> lines; // segments: bones, then correspondences
  std::vector<NodeMark> nodes;
};

// The overlay of the session's shown frame (empty before the first solve): the reference (at `reference`,
// left out when state.reference is off, with its correspondences) and the target (at `target`), each clipped
// to its placement's box; a correspondence only between two marks in their boxes.
SceneOverlay scene_overlay(const Session& session, const ViewState& state, const Placement& reference,
                           const Placement& target);

} // namespace retarget2d::viewer
