#pragma once
#include "retarget2d/mesh/mesh.h"

namespace retarget2d {

struct MeshQuality {
  int vertices = 0;
  int triangles = 0;
  double smallest_angle = 0; // degrees, over all triangles
  int below_min_angle = 0;   // triangles whose smallest angle is under the requested minimum
  int components = 0;        // edge-connected components of faces
  int boundary_loops = 0;
  int holes = 0;        // boundary loops beyond one outer loop per component
  bool manifold = true; // every vertex has one fan of faces
  double area = 0;      // pixels^2
  int inverted = 0;     // triangles with non-positive signed area (clockwise in x, y)
};

// Measures `mesh` (z ignored). `min_angle` in degrees decides `below_min_angle`; a small slack (1e-6
// degrees) keeps triangles that meet the bound exactly from counting as below it.
MeshQuality mesh_quality(const Mesh& mesh, double min_angle);

} // namespace retarget2d
