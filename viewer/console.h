#pragma once
// The viewer's Python console: the module `retarget2d` importable, and `view`, the viewer's own state, to read
// and set as the panels do (setting the weights, beta or the matcher raises the same dirty flags, so the work
// still happens once, after the UI). No ImGui here: panels.cpp draws the log and the input line.
#include "session.h"

#include <string>
#include <vector>

namespace retarget2d::viewer {

class Console {
public:
  // Starts the interpreter on first use (one per process, never stopped, not even at exit: numpy cannot be
  // loaded twice, and what a line leaves behind may hold `view`) and puts `module_dir` (the retarget2d
  // module's folder) on its path.
  explicit Console(const std::string& module_dir);

  // Runs one line as Python's prompt does (an expression statement echoes its value); what it prints, and
  // the error's first line, go to the log. Returns false when the line raised. `view` is bound to `state`
  // and `session` while it runs.
  bool run(const std::string& line, ViewState& state, const Session& session);

  // Input lines (prefixed ">>> ") and output, oldest first.
  const std::vector<std::string>& log() const { return log_; }

private:
  std::vector<std::string> log_;
};

} // namespace retarget2d::viewer
