#pragma once
#include "retarget2d/synth/motion.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// Every animal the generator draws, `seeds` of each (seed 0, the canonical one, first), captioned.
cv::Mat cast_sheet(unsigned seeds = 1);

// Eight frames evenly over the motion's cycle, textured, on one ground line, captioned.
cv::Mat motion_sheet(const Motion& motion);

} // namespace retarget2d
