// The panels without a window: ImGui fed input by hand, as a backend would, and the state they leave.
#include "panels.h"

#include <gtest/gtest.h>
#include <imgui.h>

using namespace retarget2d::viewer;

namespace {

// A headless ImGui frame: the keys in `down` held, then the panels drawn.
class Panels : public ::testing::Test {
protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 720);
    io.DeltaTime = 1.0f / 60;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // a font atlas, never uploaded
    io.KeyMap[ImGuiKey_Space] = 1, io.KeyMap[ImGuiKey_LeftArrow] = 2, io.KeyMap[ImGuiKey_RightArrow] = 3;
  }
  void TearDown() override { ImGui::DestroyContext(); }

  void frame(ViewState& state, std::initializer_list<int> down = {}) {
    ImGuiIO& io = ImGui::GetIO();
    for (bool& k : io.KeysDown) k = false;
    for (const int k : down) io.KeysDown[k] = true;
    ImGui::NewFrame();
    draw_panels(state, info);
    ImGui::EndFrame();
  }

  PanelInfo info{24, 0.3, 0, 21, 0.46};
};

bool same(const ViewState& a, const ViewState& b) {
  return a.frame == b.frame && a.playing == b.playing && a.eta == b.eta && a.gamma == b.gamma && a.beta == b.beta &&
         a.feet == b.feet && !b.match_dirty && !b.beta_dirty && !b.transfer_dirty;
}

} // namespace

TEST_F(Panels, NoInputLeavesTheStateAlone) {
  ViewState state;
  const ViewState before = state;
  for (int i = 0; i < 3; ++i) frame(state);
  EXPECT_TRUE(same(before, state));
}

TEST_F(Panels, SpacePlaysOrPausesAndArrowsStep) {
  ViewState state;
  frame(state);
  frame(state, {1}); // space: pause
  EXPECT_FALSE(state.playing);
  frame(state);
  frame(state, {1}); // released and pressed again: play
  EXPECT_TRUE(state.playing);
  frame(state);
  frame(state, {3}); // right: the next frame, paused
  EXPECT_EQ(state.frame, 1);
  EXPECT_FALSE(state.playing);
  frame(state);
  frame(state, {2});
  frame(state);
  frame(state, {2}); // left twice from 1: round to the last frame
  EXPECT_EQ(state.frame, info.frames - 1);
  EXPECT_FALSE(state.match_dirty || state.beta_dirty || state.transfer_dirty); // no re-solve asked for
}
