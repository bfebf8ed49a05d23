#include "retarget2d/mesh/mesh.h"

#include "retarget2d/error.h"

#include <string>

namespace retarget2d {

void mesh_to_matrices(const Mesh& mesh, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  V.resize(mesh.n_vertices(), 2);
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    V.row(v.idx()) << p[0], p[1];
  }
  F.resize(mesh.n_faces(), 3);
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const auto v : mesh.fv_range(f)) F(f.idx(), k++) = v.idx();
  }
}

Mesh mesh_from_matrices(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
  Mesh mesh;
  mesh.reserve(V.rows(), 3 * F.rows(), F.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) mesh.add_vertex(Mesh::Point(V(i, 0), V(i, 1), 0.0));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Mesh::VertexHandle vh[3];
    for (int k = 0; k < 3; ++k) {
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw InputError("triangle " + std::to_string(f) + " refers to vertex " + std::to_string(F(f, k)) +
                         ", out of range for " + std::to_string(V.rows()) + " vertices");
      vh[k] = mesh.vertex_handle(F(f, k));
    }
    if (!mesh.add_face(vh[0], vh[1], vh[2]).is_valid())
      throw InputError("triangle " + std::to_string(f) + " makes the mesh non-manifold");
  }
  return mesh;
}

void set_image_texcoords(Mesh& mesh, int width, int height) {
  mesh.request_vertex_texcoords2D();
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    mesh.set_texcoord2D(v, Mesh::TexCoord2D(p[0] / width, 1.0 - p[1] / height));
  }
}

} // namespace retarget2d
