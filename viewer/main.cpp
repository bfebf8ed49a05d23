// retarget2d-viewer: the reference's motion retargeted onto the target live, frame by frame, as the timeline
// plays or is scrubbed. The window, the frame loop and the screenshot; the UI is panels.cpp, the work
// session.cpp, the drawing renderer.cpp and scene.cpp, the Python console console.cpp.
#include "console.h"
#include "panels.h"
#include "renderer.h"
#include "scene.h"
#include "session.h"

#include "retarget2d/error.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/mesh/mesh.h"

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace {

using namespace retarget2d;
using namespace retarget2d::viewer;

constexpr float kPanel = 350; // screen pixels kept free for the panel on the left

// x0 y0 x1 y1 of the given positions, grown by `grow` of its size on every side.
Eigen::Vector4d box(const std::vector<Eigen::MatrixX2d>& sets, double grow) {
  Eigen::Vector2d lo = sets[0].colwise().minCoeff(), hi = sets[0].colwise().maxCoeff();
  for (const auto& V : sets) {
    lo = lo.cwiseMin(V.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(V.colwise().maxCoeff().transpose());
  }
  const Eigen::Vector2d g = grow * (hi - lo);
  return {lo.x() - g.x(), lo.y() - g.y(), hi.x() + g.x(), hi.y() + g.y()};
}

ImU32 label_colour(char label) {
  // As the core's overlays draw them: junctions red, connections orange, ends blue.
  return label == 'A'   ? IM_COL32(220, 30, 40, 255)
         : label == 'C' ? IM_COL32(240, 160, 0, 255)
                        : IM_COL32(30, 90, 220, 255);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"retarget2d-viewer: a reference motion retargeted onto a target drawing, live"};
  std::string reference, target, screenshot;
  int triangles = 2000, frame = 0, width = 1280, height = 720;
  app.add_option("--reference", reference, "reference SEQUENCE folder (OBJ frames)")->required();
  app.add_option("--target", target, "target character image")->required();
  std::string reference_image;
  app.add_option("--reference-image", reference_image, "the reference's picture (default: SEQUENCE/image.png)");
  app.add_option("--triangles", triangles, "target mesh size")->default_val(triangles)->check(CLI::Range(50, 200000));
  app.add_option("--frame", frame, "frame to start on (0-based)")->default_val(frame)->check(CLI::NonNegativeNumber);
  app.add_option("--screenshot", screenshot, "render that frame to this PNG and exit");
  std::vector<std::string> lines;
  app.add_option("--python", lines, "a line for the console to run first, e.g. \"view.beta = 1.5\" (repeatable)");
  app.add_option("--width", width, "window width")->default_val(width)->check(CLI::Range(640, 8192));
  app.add_option("--height", height, "window height")->default_val(height)->check(CLI::Range(240, 8192));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    // Everything the input can get wrong is found before a window opens.
    Session session(reference, target, triangles, reference_image);
    ViewState state = session.view_state();
    state.frame = frame;
    if (frame >= session.retargeter().frames())
      throw InputError(reference + ": has " + std::to_string(session.retargeter().frames()) + " frames, not " +
                       std::to_string(frame + 1));
    state.playing = screenshot.empty();
    if (!screenshot.empty()) {
      const std::filesystem::path parent = std::filesystem::absolute(screenshot).parent_path();
      if (!std::filesystem::is_directory(parent)) throw InputError(screenshot + ": its folder does not exist");
      if (!cv::haveImageWriter(screenshot)) throw InputError(screenshot + ": not an image format (.png, .jpg)");
    }
    session.update(state); // the first frame, for the lines below to read
    Console console(RETARGET2D_PYTHON_DIR);
    for (const std::string& line : lines)
      if (!console.run(line, state, session)) throw InputError("--python " + line + ": " + console.log().back());

    if (!glfwInit()) {
      std::cerr << "retarget2d-viewer: no display to open a window on (retarget2d run does the same job headless)\n";
      return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    if (!screenshot.empty()) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(width, height, "retarget2d", nullptr, nullptr);
    if (!window) {
      std::cerr << "retarget2d-viewer: cannot open an OpenGL 3.3 window\n";
      glfwTerminate();
      return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the user's folder
    ImGui::StyleColorsLight();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    { // the GL objects go before the context
      Renderer renderer(RETARGET2D_SHADER_DIR);
      const Retargeter& rt = session.retargeter();
      Eigen::MatrixX2d RV, TV;
      Eigen::MatrixX3i RF, TF;
      mesh_to_matrices(rt.reference().base, RV, RF);
      mesh_to_matrices(rt.target(), TV, TF);
      const int ref_mesh = renderer.add_mesh(RV, RF, {}, session.reference_texture());
      const int ref_parts = renderer.add_picture(ref_mesh, session.reference_parts());
      const int target_mesh = renderer.add_mesh(TV, TF, rt.face_order(), session.target_texture());
      const Eigen::Vector4d ref_box = box(rt.reference().frames, 0.05), target_box = box({TV}, 0.25);
      const auto show = [&] { // the solved frame's positions
        renderer.set_positions(ref_mesh, rt.reference().frames[static_cast<size_t>(session.shown_frame())]);
        renderer.set_positions(target_mesh, session.shown().V);
      };
      show();

      double last = glfwGetTime();
      int shots = 0;
      while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        int w = 0, h = 0, fw = 0, fh = 0;
        glfwGetWindowSize(window, &w, &h);
        glfwGetFramebufferSize(window, &fw, &fh);
        if (fw == 0 || fh == 0) { // minimised: nothing to draw into
          glfwWaitEvents();
          continue;
        }
        const double now = glfwGetTime();
        if (state.playing && now - last >= 1.0 / state.fps) {
          state.frame = (state.frame + 1) % rt.frames();
          last = now;
        }
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        // Laid out in window coordinates, ImGui's; drawn into the framebuffer, larger on a high-DPI screen.
        const float half = std::max(static_cast<float>(w) - kPanel, 1.0f) / (state.reference ? 2.0f : 1.0f);
        const glm::vec4 ref_view(kPanel, 0, kPanel + half, h), target_view(w - half, 0, w, h);
        const RetargetFrame& shown = session.shown();
        draw_panels(state, {rt.frames(), shown.solve_ms, shown.flipped, static_cast<int>(rt.match().pairs.size()),
                            rt.match().confidence, session.message(), session.message_is_error(), &console.log(),
                            {ref_view, target_view}});
        // The work, once, after the UI: the console's line first (it edits the state as the panels do).
        if (state.command_dirty) {
          console.run(state.command.data(), state, session);
          state.command.fill('\0'), state.command_dirty = false;
        }
        if (session.update(state)) show();
        const Placement ref_at = fit(ref_box, ref_view, state), target_at = fit(target_box, target_view, state);
        renderer.place(ref_mesh, ref_at, state.reference);
        renderer.show_picture(ref_mesh, state.parts ? ref_parts : 0);
        renderer.place(target_mesh, target_at);
        const SceneOverlay overlay = scene_overlay(session, state, ref_at, target_at);
        renderer.set_lines(overlay.lines);
        ImDrawList* marks = ImGui::GetBackgroundDrawList();
        for (const auto& n : overlay.nodes) {
          marks->AddCircleFilled(ImVec2(n.at.x, n.at.y), 4.5f, label_colour(n.label));
          const char text[2] = {n.label, 0};
          marks->AddText(ImVec2(n.at.x + 5, n.at.y - 16), label_colour(n.label), text);
        }
        ImGui::Render();
        renderer.draw(fw, fh, {w, h}, state.wireframe);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        // The panel sizes itself a frame after what it shows changes (the first frame, the work after it, an
        // export's message): the picture is taken on the third.
        if (!screenshot.empty() && ++shots == 3) {
          cv::Mat pixels(fh, fw, CV_8UC4);
          glPixelStorei(GL_PACK_ALIGNMENT, 1);
          glReadPixels(0, 0, fw, fh, GL_BGRA, GL_UNSIGNED_BYTE, pixels.data);
          cv::flip(pixels, pixels, 0); // OpenGL's rows run bottom up
          write_image(pixels, screenshot);
          std::cerr << "wrote " << screenshot << " (frame " << state.frame << ")\n";
          break;
        }
        glfwSwapBuffers(window);
      }
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
  } catch (const InputError& e) {
    std::cerr << "retarget2d-viewer: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "retarget2d-viewer: internal error: " << e.what() << "\n";
    return 1;
  }
}
