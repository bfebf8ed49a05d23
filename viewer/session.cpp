#include "session.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/run_export.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "retarget2d/render/parts_overlay.h"
#include "retarget2d/transfer/character_retargeter.h"

#include <opencv2/imgproc.hpp>

#include <filesystem>

namespace retarget2d::viewer {

Session::Session(const std::string& reference, const std::string& target, int triangles,
                 const std::string& reference_image) {
  Sequence sequence = read_sequence(reference);
  const std::string picture =
      reference_image.empty() ? (std::filesystem::path(reference) / "image.png").string() : reference_image;
  if (!reference_image.empty() || std::filesystem::exists(picture)) {
    reference_texture_ = read_image(picture).bgra;
  } else { // a sequence without its drawing (Sumner's): the base pose's silhouette, light grey
    cv::Mat mask;
    try {
      mask = mesh_mask(sequence.base);
    } catch (const InputError& e) {
      rethrow_with_file(reference, e);
    }
    reference_texture_ = cv::Mat(mask.size(), CV_8UC4, cv::Scalar(200, 200, 200, 255));
    reference_texture_.setTo(cv::Scalar(0, 0, 0, 0), mask == 0);
  }
  TargetCharacter character = target_from_image(read_image(target), target, {triangles});
  target_texture_ = character.texture, target_flanks_ = character.flanks;
  rt_ = character_retargeter(std::move(sequence), std::move(character), RetargetOptions{}, reference, target);
  reference_parts_ = parts_picture(rt_->reference().base, rt_->joints().parts, rt_->joints().borders, 1.0,
                                   reference_texture_.size());
}

static_assert(Beta::One == 0 && Beta::Alpha == 1 && Beta::Number == 2, "the panel's beta combo lists them so");

ViewState Session::view_state() const {
  const RetargetOptions& o = rt_->options();
  ViewState s;
  s.paper = o.matcher == "paper";
  s.eta = static_cast<float>(o.match.eta), s.gamma = static_cast<float>(o.match.gamma);
  s.beta = o.beta.kind, s.beta_value = static_cast<float>(o.beta.value);
  s.feet = o.transfer == Transfer::Feet;
  return s;
}

bool Session::update(ViewState& state) {
  bool changed = false;
  if (state.match_dirty) {
    state.match_dirty = false;
    try {
      rt_->set_matching(state.eta, state.gamma, state.paper ? "paper" : "default");
      message_.clear(), changed = true;
    } catch (const InputError& e) {
      message_ = std::string(e.what()) + "; the previous match is kept", message_error_ = true;
      const ViewState kept = view_state();
      state.paper = kept.paper, state.eta = kept.eta, state.gamma = kept.gamma;
    }
  }
  if (state.beta_dirty) {
    rt_->set_beta({static_cast<Beta::Kind>(state.beta), state.beta_value});
    state.beta_dirty = false, changed = true;
  }
  if (state.transfer_dirty) {
    rt_->set_transfer(state.feet ? Transfer::Feet : Transfer::Rotations);
    state.transfer_dirty = false, changed = true;
  }
  if (state.export_dirty) {
    state.export_dirty = false;
    const std::string dir = state.export_dir.data();
    try {
      if (dir.empty()) throw InputError("export: no folder given");
      RunExport e = run_export_formats(state.export_formats.data());
      e.flanks = target_flanks_;
      const RunReport r = write_run(*rt_, target_texture_, dir, e);
      message_ = "wrote " + std::to_string(r.frames) + " frames to " + dir + " (" + std::to_string(r.flipped) +
                 " triangles turned over)";
      message_error_ = false;
    } catch (const std::exception& e) { // a full disk, a folder that cannot be made: said, the viewer goes on
      message_ = e.what(), message_error_ = true;
    }
  }
  state.frame = std::clamp(state.frame, 0, rt_->frames() - 1);
  if (!changed && state.frame == shown_frame_) return false;
  shown_ = rt_->frame(state.frame);
  shown_frame_ = state.frame;
  return true;
}

} // namespace retarget2d::viewer
