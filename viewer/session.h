#pragma once
// The viewer's state and the work it asks for. The panels edit ViewState and raise its dirty flags; once per
// frame, after the UI, Session::update applies them to the retargeter and solves the shown frame. No GL
// here, so the tests drive it headless.
#include "retarget2d/transfer/retargeter.h"

#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <string_view>

namespace retarget2d::viewer {

// A text field's buffer for ImGui, holding `text` (cut to fit).
template <size_t N> constexpr std::array<char, N> text_field(std::string_view text) {
  std::array<char, N> out{};
  for (size_t i = 0; i < text.size() && i + 1 < N; ++i) out[i] = text[i];
  return out;
}

constexpr float kMinZoom = 0.25f, kMaxZoom = 16; // the view's zoom, either way from fitting both characters

// What the panels edit. Session::view_state() starts it from the retargeter's options.
struct ViewState {
  int frame = 0; // reference frame shown, 0-based
  bool playing = true;
  float fps = 12;     // playback rate
  bool paper = false; // the paper's matcher (the weights pick its pairs) instead of the default one
  float eta = 0.5f;   // matching weights (the paper's step 1 and step 2 cues)
  float gamma = 0.5f;
  int beta = Beta::One; // a Beta::Kind, as an int for the combo box
  float beta_value = 1;
  bool feet = false; // foot placement instead of the rotation copy
  bool reference = true, skeletons = true, labels = true, matches = true, wireframe = false;
  bool parts = false; // the reference drawn in its near-rigid parts, its joints orange, instead of its picture
  float zoom = 1;     // about the middle of each character's half of the screen
  float pan_x = 0, pan_y = 0; // screen pixels, both characters alike
  std::array<char, 512> command{}; // the console's input line
  bool command_dirty = false;      // it was entered: the console runs it after the UI
  std::array<char, 512> export_dir{}; // where Export writes the run (as `retarget2d run -o` does)
  std::array<char, 64> export_formats = text_field<64>("png,mp4"); // obj, png, mp4, gif, comma-separated
  bool export_dirty = false; // Export was pressed: Session::update writes the run
  // Raised by the panels, cleared by Session::update.
  bool match_dirty = false, beta_dirty = false, transfer_dirty = false;
};

// A retargeting session: the reference sequence and the target drawing, loaded once.
class Session {
public:
  // Reads the reference SEQUENCE folder and the target IMAGE, meshes the target into about `triangles`
  // triangles and builds the retargeter (the match, the factorised solver). The reference is textured with
  // `reference_image`, else its folder's image.png, else drawn as its silhouette. Throws InputError naming the
  // file at fault.
  Session(const std::string& reference, const std::string& target, int triangles = 2000,
          const std::string& reference_image = "");

  // The state showing the session as built: its matcher, weights, beta and transfer, frame 0.
  ViewState view_state() const;

  // Applies what the panels changed (the matcher or its weights: a re-match; beta: the right-hand side; foot
  // placement: one refactorisation), then solves state.frame if it or anything else changed. Returns whether
  // it solved. A re-match the retargeter refuses (too few node pairs) puts the state's matcher and weights
  // back and leaves its reason in message(). An export writes every frame with the current settings (the
  // window waits for it).
  bool update(ViewState& state);
  // What the last change or export came to when there is something to say: why it was refused (an error),
  // or where the export went.
  const std::string& message() const { return message_; }
  bool message_is_error() const { return message_error_; }

  const Retargeter& retargeter() const { return *rt_; }
  const RetargetFrame& shown() const { return shown_; }
  int shown_frame() const { return shown_frame_; }
  // BGRA pictures for the two meshes, the image's size (the reference's: its image.png, or its silhouette).
  const cv::Mat& reference_texture() const { return reference_texture_; }
  const cv::Mat& target_texture() const { return target_texture_; }
  // BGRA, the reference texture's size: its near-rigid parts and their borders (the joints orange), as the
  // joints overlay draws them.
  const cv::Mat& reference_parts() const { return reference_parts_; }

private:
  std::unique_ptr<Retargeter> rt_;
  cv::Mat reference_texture_, target_texture_, target_flanks_, reference_parts_;
  RetargetFrame shown_;
  int shown_frame_ = -1;
  std::string message_;
  bool message_error_ = false;
};

} // namespace retarget2d::viewer
