#pragma once
#include <Eigen/Core>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace retarget2d {

// Mesh-wide choices made once: double-precision points (z = 0 for the 2D characters) and texture
// coordinates, so pixel coordinates of large drawings keep sub-pixel precision.
struct MeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using TexCoord2D = OpenMesh::Vec2d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// The solver-facing view of a mesh: V  #V by 2 vertex positions (x, y), F  #F by 3 vertex indices per
// triangle, in the mesh's own vertex and face order.
void mesh_to_matrices(const Mesh& mesh, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F);

// A mesh from V (#V by 2) and F (#F by 3). Throws InputError when a face is out of range or would make the
// mesh non-manifold (OpenMesh's half-edge structure cannot hold it).
Mesh mesh_from_matrices(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

// Per-vertex texture coordinates from the image the mesh was cut from: u = x / width, v = 1 - y / height.
void set_image_texcoords(Mesh& mesh, int width, int height);

} // namespace retarget2d
