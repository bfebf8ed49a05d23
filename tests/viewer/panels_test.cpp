// The panels without a window: ImGui fed input by hand, as a backend would, and the state they leave.
#include "panels.h"
#include "scene.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h> // the hovered item's id: where a widget is, as a test engine finds it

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

  // The mouse at `at`, the left button held or not, for one frame.
  void mouse(ViewState& state, ImVec2 at, bool down) {
    ImGui::GetIO().MousePos = at, ImGui::GetIO().MouseDown[0] = down;
    frame(state);
  }

  // Clicks the widget labelled `label` in the main window at its leftmost point, found by moving the mouse
  // over the window until the widget is hovered; false when it is not there.
  bool click(ViewState& state, const char* label) {
    frame(state);
    const ImGuiID id = ImGui::FindWindowByName("retarget2d")->GetID(label);
    for (float y = 0; y < 720; y += 3)
      for (float x = 12; x < 340; x += 4) {
        mouse(state, ImVec2(x, y), false);
        if (ImGui::GetHoveredID() != id) continue;
        mouse(state, ImVec2(x, y), true);
        mouse(state, ImVec2(x, y), false);
        return true;
      }
    return false;
  }

  PanelInfo info{24, 0.3, 0, 21, 0.46, "", false, nullptr, {}};
};

bool same(const ViewState& a, const ViewState& b) {
  return a.frame == b.frame && a.playing == b.playing && a.fps == b.fps && a.paper == b.paper && a.eta == b.eta &&
         a.gamma == b.gamma && a.beta == b.beta && a.beta_value == b.beta_value && a.feet == b.feet &&
         a.reference == b.reference && a.skeletons == b.skeletons && a.labels == b.labels &&
         a.matches == b.matches && a.wireframe == b.wireframe && a.parts == b.parts && a.zoom == b.zoom &&
         a.pan_x == b.pan_x && a.pan_y == b.pan_y && a.export_dir == b.export_dir &&
         a.export_formats == b.export_formats && !b.match_dirty && !b.beta_dirty && !b.transfer_dirty &&
         !b.command_dirty && !b.export_dirty;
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

TEST_F(Panels, TheirWidgetsRaiseTheDirtyFlagsOfWhatTheyChange) {
  ViewState state;
  ASSERT_TRUE(click(state, "foot placement"));
  EXPECT_TRUE(state.feet);
  EXPECT_TRUE(state.transfer_dirty);
  EXPECT_FALSE(state.match_dirty || state.beta_dirty);

  // A weight is applied when its slider is let go: clicked at its left end, eta goes to 0.
  state = ViewState{};
  ASSERT_TRUE(click(state, "eta (bone angles)"));
  EXPECT_LT(state.eta, 0.1f);
  EXPECT_TRUE(state.match_dirty);
  EXPECT_FALSE(state.beta_dirty || state.transfer_dirty);

  state = ViewState{};
  state.zoom = 3, state.pan_x = 40;
  ASSERT_TRUE(click(state, "reset view"));
  EXPECT_EQ(state.zoom, 1);
  EXPECT_EQ(state.pan_x, 0);
  EXPECT_FALSE(state.match_dirty || state.beta_dirty || state.transfer_dirty);
}

TEST_F(Panels, TheWheelZoomsAndADragPansOverTheCharactersOnly) {
  ViewState state;
  ImGuiIO& io = ImGui::GetIO();
  mouse(state, ImVec2(900, 400), false);
  io.MouseWheel = 2;
  mouse(state, ImVec2(900, 400), false);
  io.MouseWheel = 0;
  EXPECT_NEAR(state.zoom, 1.15f * 1.15f, 1e-4);
  mouse(state, ImVec2(900, 400), true);
  for (int i = 1; i <= 10; ++i) mouse(state, ImVec2(900 + 3.0f * i, 400 - 2.0f * i), true);
  mouse(state, ImVec2(930, 380), false);
  EXPECT_GT(state.pan_x, 20); // every step of the drag counts (no threshold)
  EXPECT_LT(state.pan_y, -10);
  // Over the panel, the wheel scrolls the panel.
  const float zoom = state.zoom;
  mouse(state, ImVec2(100, 100), false);
  io.MouseWheel = 2;
  mouse(state, ImVec2(100, 100), false);
  io.MouseWheel = 0;
  EXPECT_EQ(state.zoom, zoom);
  EXPECT_FALSE(state.match_dirty || state.beta_dirty || state.transfer_dirty);
}

// Zooming keeps the character's pixel under the cursor under it, in and out.
TEST_F(Panels, TheWheelZoomsAboutThePointUnderTheCursor) {
  info.views = {{350, 0, 815, 720}, {815, 0, 1280, 720}};
  ViewState state;
  const Eigen::Vector4d box(0, 0, 1000, 600); // a character's pixels
  const glm::vec2 m(900, 400);
  const auto under = [&] { // the character's pixel under the cursor, in the target's view
    const Placement p = fit(box, info.views[1], state);
    return (m - p.offset) / p.scale;
  };
  const glm::vec2 before = under();
  ImGuiIO& io = ImGui::GetIO();
  for (const float wheel : {3.0f, -5.0f}) {
    mouse(state, ImVec2(m.x, m.y), false);
    io.MouseWheel = wheel;
    mouse(state, ImVec2(m.x, m.y), false);
    io.MouseWheel = 0;
    EXPECT_NEAR(state.zoom, std::pow(1.15f, wheel == 3 ? 3.0f : -2.0f), 1e-4);
    EXPECT_NEAR(under().x, before.x, 1e-2);
    EXPECT_NEAR(under().y, before.y, 1e-2);
  }
  EXPECT_NE(state.pan_x, 0); // the cursor is off the view's middle: the pan moved
}
