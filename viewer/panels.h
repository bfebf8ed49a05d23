#pragma once
// The viewer's UI, all of it: panels that edit ViewState and raise its dirty flags, nothing else (the work
// happens in Session::update, after the UI).
#include "session.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace retarget2d::viewer {

// What the panels show but do not edit.
struct PanelInfo {
  int frames = 1;
  double solve_ms = 0;
  int flipped = 0, pairs = 0;
  double confidence = 0;
  std::string message; // what the last change or export came to (Session::message)
  bool error = false;   // the message says why something was refused
  const std::vector<std::string>* console = nullptr; // the console's log; no console window without it
  // The screen boxes the characters are drawn in (x0 y0 x1 y1): the wheel zooms about the point under the
  // cursor in the one it is over.
  std::vector<glm::vec4> views;
};

// One window, a section per concern: timeline, matching, transfer, display, export, the last solve; and the
// console's window. Keys and the mouse outside the windows: space plays or pauses, the arrows step, the wheel
// zooms, a drag pans.
void draw_panels(ViewState& state, const PanelInfo& info);

} // namespace retarget2d::viewer
