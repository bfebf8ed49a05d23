#pragma once
#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/mesh/outline.h"
#include "retarget2d/mesh/triangulate_outline.h"

#include <string>

namespace retarget2d {

struct MeshOptions {
  int triangles = 500;                    // wanted triangle count (the paper's meshes have 300 to 600)
  double min_angle = kGuaranteedMinAngle; // degrees; sharper outline corners stay as drawn
  // Outline simplification tolerance as a fraction of the character's size (the longer side of its
  // bounding box). Coarse meshes simplify more: the tolerance is at least 10 % of the target edge
  // length, so the outline does not hold more vertices than the mesh has room for.
  double tolerance = 0.002;
  MaskOptions mask;
};

constexpr int kMinTriangles = 10;
constexpr int kMaxTriangles = 5'000'000;

struct ImageMesh {
  Mesh mesh; // triangles counter-clockwise in (x, y), texture coordinates from the image
  ForegroundMask foreground;
  Outline outline;
  int width = 0, height = 0; // of the image, pixels
  double size = 0;           // longer side of the foreground's bounding box, pixels
  double tolerance = 0;      // outline tolerance used, pixels
  double max_edge = 0;       // edge-length bound that met the triangle count, pixels
  int triangulations = 0;    // refinement runs it took to meet the count
};

// Foreground -> outline -> quality triangle mesh with close to `options.triangles` triangles: the edge
// bound is found by a secant search on the measured count (counts over 20k are first calibrated at 20k).
ImageMesh mesh_from_foreground(const ForegroundMask& foreground, int width, int height, const MeshOptions& options);

// foreground_mask and mesh_from_foreground of an image already read; InputErrors name `name`.
ImageMesh mesh_from_image(const Image& image, const std::string& name, const MeshOptions& options = {});

// read_image, then the above; InputErrors name `path`.
ImageMesh mesh_from_image(const std::string& path, const MeshOptions& options = {});

} // namespace retarget2d
