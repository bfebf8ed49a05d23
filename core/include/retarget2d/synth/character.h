#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace retarget2d {

// A side-view cartoon quadruped drawn from a small parametric anatomy: the project's own characters,
// with exact ground truth, for the demo, for tests and for teaching.
//
// The anatomy is a tree of segments hanging from the hip, each a tapered capsule; lengths are in body
// lengths (hip to withers = 1), angles in degrees in image axes (0 = facing direction, 90 = down).
struct Anatomy {
  enum class Layer { Far, Body, Near }; // drawing order: far legs, then body, then near legs
  enum class Tone { Coat, Shade, Dark, Mane };
  struct Segment {
    std::string name;   // the joint this segment ends at ("knee_front_near")
    std::string parent; // the joint it starts from; "hip" is the root
    double length = 0, angle = 0;
    double r0 = 0, r1 = 0; // radius at the start and at the end
    Layer layer = Layer::Body;
    Tone tone = Tone::Coat;
  };
  std::string animal;
  std::vector<Segment> segments;      // parents before children
  cv::Scalar coat, shade, dark, mane; // BGR colours of the tones
};

// The animals the generator draws.
std::vector<std::string> animal_names();

// The anatomy of `animal`; seed 0 is the canonical character, other seeds vary proportions and pose
// within ranges wider than the paper's cast (thick legs, long necks, short tails). Throws InputError for
// an unknown animal.
Anatomy animal_anatomy(const std::string& animal, unsigned seed = 0);

struct DrawnCharacter {
  cv::Mat image;                                 // BGRA, transparent background, anti-aliased
  Skeleton skeleton;                             // the generator's own joints and bones, labelled A/C/E
  std::map<std::string, Eigen::Vector2d> joints; // every named joint, pixels
  // Semantic points in the shared landmark format: head_tip, tail_tip, front_hooves, hind_hooves, extras.
  Eigen::Vector2d head_tip, tail_tip;
  std::vector<Eigen::Vector2d> front_hooves, hind_hooves, ear_tips;
};

// Draws `anatomy` facing right, `width` pixels wide (the height follows the proportions).
DrawnCharacter draw_character(const Anatomy& anatomy, int width = 1000);

// `retarget2d.landmarks/1` JSON of a drawn character (the shared landmarks' fields plus "joints").
std::string landmarks_to_json(const DrawnCharacter& character);

} // namespace retarget2d
