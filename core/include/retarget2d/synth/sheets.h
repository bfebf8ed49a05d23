#pragma once
#include "retarget2d/synth/motion.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// Every animal the generator draws, `seeds` of each (seed 0, the canonical one, first), captioned; with
// `skeletons`, each with its extracted skeleton drawn over it (skeleton_from_mask, default options).
cv::Mat cast_sheet(unsigned seeds = 1, bool skeletons = false);

// Eight frames evenly over the motion's cycle, textured, on one ground line, captioned.
cv::Mat motion_sheet(const Motion& motion);

} // namespace retarget2d
