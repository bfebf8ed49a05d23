#include "retarget2d/transfer/character_retargeter.h"

#include "retarget2d/error.h"

namespace retarget2d {

std::unique_ptr<Retargeter> character_retargeter(Sequence reference, TargetCharacter target,
                                                 const RetargetOptions& options, const std::string& reference_name,
                                                 const std::string& target_name, const MotionJoints* joints) {
  check_matcher(options.matcher); // the options' fault, not either file's
  MotionJoints found;
  if (!joints) {
    try {
      found = motion_joints(reference);
    } catch (const InputError& e) {
      rethrow_with_file(reference_name, e);
    }
    joints = &found;
  }
  try {
    return std::make_unique<Retargeter>(std::move(reference), std::move(target.mesh.mesh), std::move(target.skeleton),
                                        options, joints, std::move(target.stems));
  } catch (const InputError& e) {
    rethrow_with_file(target_name, e);
  }
}

} // namespace retarget2d
