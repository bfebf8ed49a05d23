#include "panels.h"

#include "scene.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace retarget2d::viewer {
namespace {

// Space plays or pauses, the arrow keys step a frame (pausing), whichever panel has the focus; over the
// characters, the wheel zooms and a drag pans.
void input(ViewState& s, const PanelInfo& info) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    if (io.MouseWheel != 0) {
      const float zoom = std::clamp(s.zoom * std::pow(1.15f, io.MouseWheel), kMinZoom, kMaxZoom);
      // The point under the cursor stays under it: the view zooms about its middle, so the pan moves by what
      // the zoom moves that point.
      const glm::vec2 m(io.MousePos.x, io.MousePos.y), pan(s.pan_x, s.pan_y);
      for (const glm::vec4& v : info.views)
        if (inside(m, v)) {
          const glm::vec2 c((v.x + v.z) / 2, (v.y + v.w) / 2), moved = (m - c) - (m - c - pan) * (zoom / s.zoom);
          s.pan_x = moved.x, s.pan_y = moved.y;
          break;
        }
      s.zoom = zoom;
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) s.pan_x += io.MouseDelta.x, s.pan_y += io.MouseDelta.y;
  }
  if (io.WantTextInput) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) s.playing = !s.playing;
  const int step = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))  ? 1
                   : ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)) ? -1
                                                                                  : 0;
  if (step != 0) s.frame = (s.frame + step + info.frames) % info.frames, s.playing = false;
}

void timeline(ViewState& s, const PanelInfo& info) {
  if (ImGui::Button(s.playing ? "Pause" : "Play")) s.playing = !s.playing;
  ImGui::SameLine();
  // Scrubbing stops the playback where the slider is left.
  if (ImGui::SliderInt("frame", &s.frame, 0, info.frames - 1)) s.playing = false;
  ImGui::SliderFloat("fps", &s.fps, 1, 60, "%.0f");
}

void matching(ViewState& s) {
  int matcher = s.paper ? 1 : 0;
  const char* matchers[] = {"default (body plan)", "the paper's"};
  if (ImGui::Combo("matcher", &matcher, matchers, 2)) s.paper = matcher == 1, s.match_dirty = true;
  // A re-match costs milliseconds to tens of them: applied when the slider is let go, not at every step.
  ImGui::SliderFloat("eta (bone angles)", &s.eta, 0, 1, "%.2f");
  s.match_dirty |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::SliderFloat("gamma (bone lengths)", &s.gamma, 0, 1, "%.2f");
  s.match_dirty |= ImGui::IsItemDeactivatedAfterEdit();
  if (!s.paper) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("The body plan picks the pairs; the weights only score them.");
    ImGui::PopStyleColor();
  }
}

void transfer(ViewState& s) {
  const char* kinds[] = {"one", "alpha", "number"};
  s.beta_dirty |= ImGui::Combo("beta", &s.beta, kinds, 3);
  if (s.beta == Beta::Number) s.beta_dirty |= ImGui::SliderFloat("beta value", &s.beta_value, 0.25f, 4, "%.2f");
  s.transfer_dirty |= ImGui::Checkbox("foot placement", &s.feet);
}

void exporting(ViewState& s) {
  ImGui::InputText("folder", s.export_dir.data(), s.export_dir.size());
  ImGui::InputText("formats", s.export_formats.data(), s.export_formats.size());
  if (ImGui::Button("export every frame")) s.export_dirty = true;
}

void display(ViewState& s) {
  ImGui::Checkbox("reference", &s.reference);
  ImGui::SameLine();
  ImGui::Checkbox("wireframe", &s.wireframe);
  ImGui::Checkbox("skeletons", &s.skeletons);
  ImGui::SameLine();
  ImGui::Checkbox("A/C/E labels", &s.labels);
  ImGui::Checkbox("correspondences", &s.matches);
  ImGui::SameLine();
  ImGui::Checkbox("motion parts", &s.parts);
  if (ImGui::Button("reset view")) s.zoom = 1, s.pan_x = s.pan_y = 0;
}

void console(ViewState& s, const std::vector<std::string>& log) {
  ImGui::SetNextWindowPos(ImVec2(8, ImGui::GetIO().DisplaySize.y - 208), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(560, 200), ImGuiCond_FirstUseEver);
  ImGui::Begin("Python");
  const float input = ImGui::GetFrameHeightWithSpacing();
  ImGui::BeginChild("log", ImVec2(0, -input));
  for (const std::string& line : log) ImGui::TextWrapped("%s", line.c_str());
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f); // follow the newest line
  ImGui::EndChild();
  ImGui::PushItemWidth(-1);
  if (ImGui::InputText("##line", s.command.data(), s.command.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
    s.command_dirty = s.command[0] != '\0';
    ImGui::SetKeyboardFocusHere(-1); // keep typing
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

} // namespace

void draw_panels(ViewState& state, const PanelInfo& info) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  // As tall as what it shows (a section opened, a message), 330 wide.
  ImGui::SetNextWindowSizeConstraints(ImVec2(330, 0), ImVec2(330, FLT_MAX));
  input(state, info);
  ImGui::Begin("retarget2d", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushItemWidth(-150); // room for the labels
  if (ImGui::CollapsingHeader("Timeline", ImGuiTreeNodeFlags_DefaultOpen)) timeline(state, info);
  if (ImGui::CollapsingHeader("Matching", ImGuiTreeNodeFlags_DefaultOpen)) matching(state);
  if (ImGui::CollapsingHeader("Transfer", ImGuiTreeNodeFlags_DefaultOpen)) transfer(state);
  if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) display(state);
  if (ImGui::CollapsingHeader("Export")) exporting(state);
  ImGui::Separator();
  ImGui::Text("%d node pairs, confidence %.2f", info.pairs, info.confidence);
  ImGui::Text("frame solved in %.1f ms, %d turned triangles", info.solve_ms, info.flipped);
  if (!info.message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, info.error ? ImVec4(0.75f, 0.1f, 0.1f, 1) : ImVec4(0.1f, 0.45f, 0.1f, 1));
    ImGui::TextWrapped("%s", info.message.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopItemWidth();
  ImGui::End();
  if (info.console) console(state, *info.console);
}

} // namespace retarget2d::viewer
