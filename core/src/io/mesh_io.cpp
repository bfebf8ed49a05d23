#include "retarget2d/io/mesh_io.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <algorithm>
#include <filesystem>

namespace retarget2d {
namespace {

// Enough digits that a pixel coordinate survives a write and read unchanged.
constexpr std::streamsize kPrecision = 17;

std::string extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void check_extension(const std::string& path) {
  const std::string ext = extension(path);
  if (ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path + ": unknown mesh format '" + ext + "' (use .obj, .off or .ply)");
}

} // namespace

Mesh read_mesh(const std::string& path) {
  check_extension(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  Mesh mesh;
  mesh.request_vertex_texcoords2D();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexTexCoord;
  if (!OpenMesh::IO::read_mesh(mesh, path, opt)) throw InputError(path + ": not a readable mesh");
  if (!opt.check(OpenMesh::IO::Options::VertexTexCoord)) mesh.release_vertex_texcoords2D();
  if (mesh.n_faces() == 0) throw InputError(path + ": the mesh has no faces");
  return mesh;
}

void write_mesh(const Mesh& mesh, const std::string& path) {
  check_extension(path);
  omlog().disable(); // OpenMesh logs every write ("[OBJWriter] : write file") on the program's output
  OpenMesh::IO::Options opt;
  if (mesh.has_vertex_texcoords2D()) opt += OpenMesh::IO::Options::VertexTexCoord;
  write_atomically(path, [&](const std::string& tmp) {
    if (!OpenMesh::IO::write_mesh(mesh, tmp, opt, kPrecision)) throw InputError(path + ": cannot be written");
  });
}

} // namespace retarget2d
