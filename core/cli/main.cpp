// The retarget2d command line: argument parsing only; every sub-command calls the library.
#include "commands.h"

#include "retarget2d/error.h"
#include "retarget2d/mesh/mesh_from_image.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  using namespace retarget2d;
  CLI::App app{"retarget2d: move one 2D cartoon character the way another one moves"};
  app.require_subcommand(1);

  cli::MeshArgs mesh;
  CLI::App* mesh_cmd = app.add_subcommand("mesh", "image -> foreground -> outline -> quality triangle mesh");
  mesh_cmd->add_option("IMAGE", mesh.image, "character image (PNG, JPEG, BMP, TIFF, GIF)")->required();
  mesh_cmd->add_option("-o,--output", mesh.output, "mesh to write (.obj, .off or .ply)")->required();
  mesh_cmd->add_option("--triangles", mesh.triangles, "wanted triangle count")
      ->default_val(mesh.triangles)
      ->check(CLI::Range(kMinTriangles, kMaxTriangles));
  mesh_cmd->add_option("--min-angle", mesh.min_angle, "smallest triangle angle, degrees (guaranteed up to 20.7)")
      ->default_val(mesh.min_angle)
      ->check(CLI::Range(1.0, 30.0));
  mesh_cmd->add_option("--overlay", mesh.overlay, "PNG of the mesh over the image (bad triangles orange)");
  mesh_cmd->add_flag("--json", mesh.json, "print a one-object summary on stdout");

  cli::DrawArgs draw;
  CLI::App* draw_cmd = app.add_subcommand("draw", "draw one of the project's cartoon animals with its ground truth");
  draw_cmd->add_option("ANIMAL", draw.animal, "animal to draw")->required();
  draw_cmd->add_option("-o,--output", draw.output, "folder for image.png, skeleton.json, landmarks.json")->required();
  draw_cmd->add_option("--seed", draw.seed, "0: the canonical character; others vary proportions and pose")
      ->default_val(draw.seed);
  draw_cmd->add_option("--width", draw.width, "image width, pixels")
      ->default_val(draw.width)
      ->check(CLI::Range(64, 8192));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "retarget2d: " << e.what() << " (see --help)\n";
    return 2;
  }

  try {
    if (*mesh_cmd) return cli::mesh_command(mesh);
    if (*draw_cmd) return cli::draw_command(draw);
  } catch (const InputError& e) {
    std::cerr << "retarget2d: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "retarget2d: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
