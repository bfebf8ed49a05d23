#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/io/text_file.h"
#include "retarget2d/synth/character.h"

#include <filesystem>

namespace retarget2d::cli {

int draw_command(const DrawArgs& args) {
  const DrawnCharacter c = draw_character(animal_anatomy(args.animal, args.seed), args.width);
  std::error_code ec;
  std::filesystem::create_directories(args.output, ec);
  if (!std::filesystem::is_directory(args.output)) throw InputError(args.output + ": cannot make this folder");
  write_image(c.image, args.output + "/image.png");
  write_skeleton(c.skeleton, args.output + "/skeleton.json");
  write_text(landmarks_to_json(c), args.output + "/landmarks.json");
  return 0;
}

} // namespace retarget2d::cli
