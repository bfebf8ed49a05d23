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

  cli::SkeletonArgs skeleton;
  CLI::App* skeleton_cmd =
      app.add_subcommand("skeleton", "pruned skeleton with A/C/E node labels, of an image, a mesh or a skeleton file");
  skeleton_cmd->add_option("INPUT", skeleton.input, "image, mesh (.obj .off .ply) or skeleton (.json, checked)")
      ->required();
  skeleton_cmd->add_option("-o,--output", skeleton.output, "skeleton JSON to write")->required();
  skeleton_cmd->add_option("--overlay", skeleton.overlay, "PNG of the skeleton over the character");
  skeleton_cmd->add_option("--image", skeleton.image, "for a skeleton file: the character it belongs to");
  skeleton_cmd->add_option("--corners", skeleton.corners, "corners the outline keeps under curve evolution")
      ->default_val(skeleton.corners)
      ->check(CLI::Range(4, 400));
  skeleton_cmd->add_flag("--json", skeleton.json, "print a one-object summary on stdout");

  cli::DrawArgs draw;
  CLI::App* draw_cmd = app.add_subcommand("draw", "draw one of the project's cartoon animals with its ground truth");
  draw_cmd->add_option("ANIMAL", draw.animal, "animal to draw")->required();
  draw_cmd->add_option("-o,--output", draw.output, "folder for image.png, skeleton.json, landmarks.json")->required();
  draw_cmd->add_option("--seed", draw.seed, "0: the canonical character; others vary proportions and pose")
      ->default_val(draw.seed);
  draw_cmd->add_option("--width", draw.width, "image width, pixels")
      ->default_val(draw.width)
      ->check(CLI::Range(64, 8192));

  cli::CastArgs cast;
  CLI::App* cast_cmd = app.add_subcommand("cast", "contact sheet of every animal the generator draws");
  cast_cmd->add_option("-o,--output", cast.output, "PNG to write")->required();
  cast_cmd->add_option("--seeds", cast.seeds, "characters per animal: seed 0 (canonical) and the next ones")
      ->default_val(cast.seeds)
      ->check(CLI::Range(1, 64));
  cast_cmd->add_flag("--skeletons", cast.skeletons, "draw each character's extracted skeleton over it");

  cli::MotionArgs motion;
  CLI::App* motion_cmd =
      app.add_subcommand("motion", "animate one of the project's animals: a SEQUENCE with ground-truth joints");
  motion_cmd->add_option("ANIMAL", motion.animal, "animal to animate")->required();
  motion_cmd->add_option("GAIT", motion.gait, "walk or gallop")->required();
  motion_cmd->add_option("-o,--output", motion.output, "folder for base.obj, frame_*.obj, image.png, joints.json")
      ->required();
  motion_cmd->add_option("--recipe", motion.options.recipe, "how the mesh follows the skeleton: smooth or stretch")
      ->default_val(motion.options.recipe);
  motion_cmd->add_option("--frames", motion.options.frames, "frames over one cycle")
      ->default_val(motion.options.frames)
      ->check(CLI::Range(2, 1000));
  motion_cmd->add_option("--triangles", motion.options.triangles, "triangles asked of the mesh stage")
      ->default_val(motion.options.triangles)
      ->check(CLI::Range(kMinTriangles, 100000));
  motion_cmd->add_option("--sheet", motion.sheet, "PNG strip of 8 frames over the cycle");

  cli::JointsArgs joints;
  CLI::App* joints_cmd = app.add_subcommand(
      "joints", "motion-based joints of a reference SEQUENCE: near-rigid parts, joints, corrected skeleton");
  joints_cmd->add_option("SEQUENCE", joints.sequence, "folder of OBJ frames (base.obj the base pose)")->required();
  joints_cmd->add_option("-o,--output", joints.output, "retarget2d.joints/1 JSON to write")->required();
  joints_cmd->add_option("--overlay", joints.overlay, "PNG of the parts, joints and corrected skeleton");
  joints_cmd->add_option("--skeleton", joints.skeleton, "a skeleton JSON to correct instead of the extracted one");
  joints_cmd->add_flag("--json", joints.json, "print a one-object summary on stdout");

  cli::MatchArgs match;
  CLI::App* match_cmd = app.add_subcommand("match", "skeleton correspondence between a reference and a target");
  match_cmd->add_option("REFERENCE", match.reference, "image, mesh, SEQUENCE folder or skeleton JSON")->required();
  match_cmd->add_option("TARGET", match.target, "image, mesh, SEQUENCE folder or skeleton JSON")->required();
  match_cmd->add_option("-o,--output", match.output, "retarget2d.match/1 JSON to write")->required();
  match_cmd->add_option("--matcher", match.matcher, "default, or paper (the paper's three steps as written)")
      ->default_val(match.matcher)
      ->check(CLI::IsMember({"default", "paper"}));
  match_cmd->add_option("--eta", match.eta, "weight of the paper's step 1 (bone angles) in each pair's score")
      ->default_val(match.eta)
      ->check(CLI::Range(0.0, 1.0));
  match_cmd->add_option("--gamma", match.gamma, "weight of the paper's step 2 (bone lengths)")
      ->default_val(match.gamma)
      ->check(CLI::Range(0.0, 1.0));
  match_cmd->add_option("--pairs", match.pairs, "correspondences given by hand (retarget2d.pairs/1 JSON)");
  match_cmd->add_option("--overlay", match.overlay, "PNG of both characters with the matched pairs");
  match_cmd->add_flag("--json", match.json, "print a one-object summary on stdout");

  cli::RunArgs run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "the whole pipeline: the reference's motion onto the target, every frame, with exports");
  run_cmd->add_option("--reference", run.reference, "reference SEQUENCE folder (OBJ frames, base.obj the base pose)")
      ->required();
  run_cmd->add_option("--target", run.target, "target character image")->required();
  run_cmd->add_option("-o,--output", run.output, "folder to write (replaced only when the run is complete)")
      ->required();
  run_cmd->add_option("--triangles", run.triangles, "triangles of the target mesh")
      ->default_val(run.triangles)
      ->check(CLI::Range(kMinTriangles, kMaxTriangles));
  run_cmd->add_option("--beta", run.beta, "scale across each bone: one, alpha or a positive number")
      ->default_val(run.beta);
  run_cmd->add_option("--root-scale", run.root_scale, "the root's translation scale (0: the characters' size ratio)")
      ->default_val(run.root_scale)
      ->check(CLI::Range(0.0, 100.0));
  run_cmd
      ->add_option("--carry-gradients", run.carry_gradients,
                   "how much of each triangle's matrix is the reference's own deformation there (0: the bones' "
                   "rotations only)")
      ->default_val(run.carry_gradients)
      ->check(CLI::Range(0.0, 1.0));
  run_cmd
      ->add_option("--transfer", run.transfer,
                   "rotations (the paper's bone rotation copy) or feet (foot placement by inverse kinematics)")
      ->default_val(run.transfer)
      ->check(CLI::IsMember({"rotations", "feet"}));
  run_cmd->add_option("--matcher", run.matcher, "default, or paper")
      ->default_val(run.matcher)
      ->check(CLI::IsMember({"default", "paper"}));
  run_cmd->add_option("--eta", run.eta, "weight of step 1 (bone angles)")
      ->default_val(run.eta)
      ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--gamma", run.gamma, "weight of step 2 (bone lengths)")
      ->default_val(run.gamma)
      ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--pairs", run.pairs, "correspondences given by hand (retarget2d.pairs/1 JSON)");
  run_cmd->add_option("--formats", run.formats, "comma-separated exports: obj, png, mp4, gif")
      ->default_val(run.formats);
  run_cmd->add_flag("--json", run.json, "print a one-object summary on stdout");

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
    if (*skeleton_cmd) return cli::skeleton_command(skeleton);
    if (*draw_cmd) return cli::draw_command(draw);
    if (*cast_cmd) return cli::cast_command(cast);
    if (*motion_cmd) return cli::motion_command(motion);
    if (*joints_cmd) return cli::joints_command(joints);
    if (*match_cmd) return cli::match_command(match);
    if (*run_cmd) return cli::run_command(run);
  } catch (const InputError& e) {
    std::cerr << "retarget2d: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "retarget2d: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
