#pragma once
#include "retarget2d/skeleton/skeleton.h"
#include "retarget2d/synth/anatomy.h"

#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace retarget2d {

struct DrawnCharacter {
  cv::Mat image;                                 // BGRA, transparent background, anti-aliased
  Skeleton skeleton;                             // the generator's own joints and bones, labelled A/C/E
  std::map<std::string, Eigen::Vector2d> joints; // every named joint, pixels
  std::vector<std::string> node_names;           // the joint each skeleton node (by id) stands for
  // Semantic points in the shared landmark format, on the drawn outline: the tips of the nose, the tail
  // and each foot (near first), and in `extras` every other tip that sticks out (ears, horns, antlers, a hump).
  Eigen::Vector2d head_tip, tail_tip;
  std::vector<Eigen::Vector2d> front_hooves, hind_hooves;
  std::map<std::string, Eigen::Vector2d> extras;
  std::vector<std::string> hidden; // tips (by joint name) that do not stick out of the silhouette
  // Where the anatomy lies in the picture: pixel = (body-length point - origin) * scale.
  Eigen::Vector2d origin;
  double scale = 1;
  Eigen::Vector2d pixel(const Eigen::Vector2d& q) const { return (q - origin) * scale; }
};

// Draws `anatomy` facing right, `width` pixels wide (the height follows the proportions).
DrawnCharacter draw_character(const Anatomy& anatomy, int width = 1000);

// Where a mesh of `drawn` (drawn from `anatomy`) that moves the legs is cut: CV_8U, 255 along the outer
// edge of each near leg's outline where it lies over the body or a far leg, but for a hinge over the top
// of the leg, so the leg slides over what is behind it (a single-layer mesh joined there tears).
cv::Mat leg_cuts(const Anatomy& anatomy, const DrawnCharacter& drawn);

// `retarget2d.landmarks/1` JSON of a drawn character (the shared landmarks' fields plus "joints").
std::string landmarks_to_json(const DrawnCharacter& character);

} // namespace retarget2d
