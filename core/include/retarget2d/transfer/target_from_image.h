#pragma once
#include "retarget2d/image/read_image.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/skeleton/skeleton.h"
#include "retarget2d/transfer/leg_slits.h"

#include <string>

namespace retarget2d {

// A target character ready to retarget: its mesh, cut where overlapping legs would glue it (leg_slits),
// the skeleton of the whole silhouette (what the matching reads) and the stems the slits part (which the
// transfer doubles, so each such leg has its own bones up to the body).
struct TargetCharacter {
  ImageMesh mesh;
  Skeleton skeleton;
  std::vector<LegStem> stems;
  int slit_pixels = 0; // pixels cut (slits and flank cuts); 0 when nothing is
  cv::Mat flanks;      // CV_8U, the image's size: 255 on the flank cuts (LegSlits::flanks), to draw them closed
  // BGRA, the image's size: the drawing to texture the frames with, transparent off the character (a
  // silhouette on a coloured background, as MPEG-7's white on black, would otherwise bring its background
  // in wherever a frame samples just outside the outline); a flat white silhouette is made mid grey, to show
  // on white.
  cv::Mat texture;
};

struct TargetOptions {
  int triangles = 2000; // of the mesh
  bool slits = true;    // cut overlapping legs apart
  bool flanks = true;   // and near legs drawn over the body free of it (with `slits`)
};

// Throws InputError naming `name` when the image has no usable character or skeleton.
TargetCharacter target_from_image(const Image& image, const std::string& name, const TargetOptions& options = {});

} // namespace retarget2d
