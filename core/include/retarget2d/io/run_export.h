#pragma once
#include "retarget2d/transfer/retargeter.h"

#include <opencv2/core.hpp>

#include <functional>
#include <string>

namespace retarget2d {

struct RunExport {
  bool obj = true, png = true, mp4 = true, gif = false; // --formats
  double fps = 24;
  double grow = 8; // slits open by less than about twice this (pixels) are drawn closed (render_slit)
  cv::Mat flanks;  // the target's flank cuts (TargetCharacter::flanks): the gaps they open drawn closed
  // Called after each frame is solved and after each is rendered: (stage, done, total).
  std::function<void(const char* stage, int done, int total)> progress;
};

// RunExport's formats from a comma-separated list of obj, png, mp4 and gif (the rest as default). Throws
// InputError naming `option` (e.g. "--formats") for an unknown format.
RunExport run_export_formats(const std::string& list, const std::string& option = "formats");

// What a whole run measured, as report.json holds it.
struct RunReport {
  int frames = 0, flipped = 0; // flipped triangles summed over all frames
  double solve_ms = 0;         // mean per frame
  std::string json;            // `retarget2d.report/1`
};

// Every frame of `retargeter` into OUTDIR (see the interface): report.json, match.json, mesh/base.obj and
// mesh/frame_NNNN.obj, frames/frame_NNNN.png (the target textured with its own picture on a transparent
// canvas that holds every frame), animation.mp4 and animation.gif as asked (at most 1920 pixels a side, and
// smaller for long motions, so that their frames fit in 1 GB); with png also match.png (the matched
// skeletons) and sheet.png (eight frames, the reference's over the target's). Everything is written into a
// temporary folder beside OUTDIR and renamed onto it when whole (an OUTDIR already there is replaced only
// then). Throws InputError when OUTDIR's folder cannot be written.
//   texture  BGRA picture the target mesh was cut from (its vertices are pixels of it)
//   timings  extra figures for the report (name, seconds), e.g. the stages before the retargeter
RunReport write_run(const Retargeter& retargeter, const cv::Mat& texture, const std::string& outdir,
                    const RunExport& options = {}, const std::vector<std::pair<std::string, double>>& timings = {});

} // namespace retarget2d
