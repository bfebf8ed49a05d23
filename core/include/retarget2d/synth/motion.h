#pragma once
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/synth/character.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace retarget2d {

// How a reference motion is made. The two recipes move the same skeleton the same way; they differ in
// how the mesh follows it, so that the joint finder can be shown not to depend on the recipe:
//   smooth   weights blended over 0.2 of the trunk's radius, smoothed further only where a triangle folds
//   stretch  weights blended over half that, and the trunk squashes and stretches by 6 % twice a cycle
struct MotionOptions {
  int frames = 24;     // over one cycle
  int triangles = 800; // asked of the mesh stage; the leg cuts add some
  int width = 1000;    // of the character's picture, pixels
  std::string recipe = "smooth";
};

// A motion made by the project: the character's mesh in its base pose, the mesh in every frame, and the
// ground truth.
struct Motion {
  std::string animal, gait, recipe;
  DrawnCharacter character;             // the base pose: picture (the texture), skeleton, joints
  Mesh mesh;                            // base pose, texture coordinates from character.image
  std::vector<Eigen::MatrixX2d> frames; // #V by 2 vertex positions per frame, pixels of the picture
  std::vector<Eigen::MatrixX2d> joints; // #nodes by 2 ground-truth skeleton node positions per frame
  std::vector<std::string> stretched;   // segments whose length changes by design (squash and stretch)
  // Joints drawn over by another part in the base pose (the far legs' tops behind the body): a
  // single-layer mesh carries what is drawn there, so these are ground truth the mesh cannot follow.
  std::vector<std::string> hidden;
  std::vector<int> face_layers; // per face 0 far, 1 body, 2 near: the order to draw them in
  double sigma = 0;             // the weights' blending distance it settled on, pixels
};

// Poses the animal's skeleton over one cycle of `gait` and deforms its mesh with smooth skinning
// weights, widening the blend until no triangle inverts in any frame. Throws InputError for an unknown
// animal, gait or recipe.
Motion make_motion(const std::string& animal, const std::string& gait, const MotionOptions& options = {});

// `retarget2d.motion-joints/1`: the base skeleton, the joint name of each node, and every node's position
// in every frame (one entry per frame file).
std::string motion_joints_to_json(const Motion& motion);

// DIR/base.obj, DIR/frame_0001.obj ..., DIR/image.png (the texture), DIR/skeleton.json (base pose),
// DIR/joints.json; each file written atomically.
void write_motion(const Motion& motion, const std::string& dir);

} // namespace retarget2d
