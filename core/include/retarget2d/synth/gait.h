#pragma once
#include "retarget2d/synth/anatomy.h"

#include <string>
#include <vector>

namespace retarget2d {

// The gaits the generator animates:
//   walk    four-beat lateral sequence (hind, fore of one side, then the other); a pace (both legs of one
//           side together) for animals that pace, as camels do
//   gallop  transverse gallop for hoofed animals, rotary gallop (the cats' and dogs' run) for pawed ones
std::vector<std::string> gait_names();

// The pose at `phase` (cycles; any real, only the fraction counts) of `gait`, its swing, flexion and body
// motion scaled by `amplitude` (1 = the gait's own). Throws InputError for an unknown gait.
Pose gait_pose(const Anatomy& rest, const std::string& gait, double phase, double amplitude = 1);

} // namespace retarget2d
