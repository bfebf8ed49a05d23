// The generator's commands: draw, cast, motion.
#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/io/text_file.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/synth/sheets.h"

#include <filesystem>

namespace retarget2d::cli {
namespace {

void make_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": cannot make this folder");
}

} // namespace

int draw_command(const DrawArgs& args) {
  const DrawnCharacter c = draw_character(animal_anatomy(args.animal, args.seed), args.width);
  make_folder(args.output);
  write_image(c.image, args.output + "/image.png");
  write_skeleton(c.skeleton, args.output + "/skeleton.json");
  write_text(landmarks_to_json(c), args.output + "/landmarks.json");
  return 0;
}

int cast_command(const CastArgs& args) {
  check_writable(args.output);
  write_image(cast_sheet(args.seeds, args.skeletons), args.output);
  return 0;
}

int motion_command(const MotionArgs& args) {
  if (!args.sheet.empty()) check_writable(args.sheet);
  const Motion m = make_motion(args.animal, args.gait, args.options);
  make_folder(args.output);
  write_motion(m, args.output);
  if (!args.sheet.empty()) write_image(motion_sheet(m), args.sheet);
  return 0;
}

} // namespace retarget2d::cli
