#pragma once
#include "retarget2d/mesh/mesh.h"

#include <string>

namespace retarget2d {

// Reads an OBJ, OFF or PLY triangle mesh (by extension) through OpenMesh's IO, with vertex texture
// coordinates when the file has them. Throws InputError naming the file when it is missing, unreadable,
// empty or not made of triangles.
Mesh read_mesh(const std::string& path);

// Writes `mesh` as OBJ, OFF or PLY (by extension), with texture coordinates when the mesh has them, in
// full double precision, atomically (see write_atomically). Throws InputError on an unknown extension
// or an unwritable path.
void write_mesh(const Mesh& mesh, const std::string& path);

} // namespace retarget2d
