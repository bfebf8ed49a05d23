#pragma once
#include "retarget2d/transfer/retargeter.h"
#include "retarget2d/transfer/target_from_image.h"

#include <memory>
#include <string>

namespace retarget2d {

// The Retargeter of a reference sequence and a target character made from its drawing (target_from_image),
// as the command line, the viewer and the Python module build it: the reference's joints found unless given,
// the target's slit stems passed on. Throws InputError prefixed with `reference_name` for a reference the
// joints cannot be read from, with `target_name` for a target that cannot be matched (fewer than three node
// pairs: a disc has no limbs to match).
std::unique_ptr<Retargeter> character_retargeter(Sequence reference, TargetCharacter target,
                                                 const RetargetOptions& options, const std::string& reference_name,
                                                 const std::string& target_name, const MotionJoints* joints = nullptr);

} // namespace retarget2d
