#include "retarget2d/error.h"
#include "retarget2d/io/mesh_io.h"
#include "retarget2d/mesh/mesh.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

namespace {

Mesh two_triangles() {
  Eigen::MatrixX2d V(4, 2);
  V << 0.125, 0.5, 100.0000001, 0.25, 100.5, 80.75, 0.1, 79.3333333333;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Mesh m = mesh_from_matrices(V, F);
  set_image_texcoords(m, 200, 100);
  return m;
}

} // namespace

TEST(MeshIo, RoundTripsObjOffPlyExactly) {
  test::TempDir tmp;
  const Mesh m = two_triangles();
  Eigen::MatrixX2d V0, V1;
  Eigen::MatrixX3i F0, F1;
  mesh_to_matrices(m, V0, F0);
  for (const std::string ext : {"obj", "off", "ply"}) {
    const std::string path = tmp.file("m." + ext);
    write_mesh(m, path);
    const Mesh r = read_mesh(path);
    mesh_to_matrices(r, V1, F1);
    EXPECT_EQ(F1, F0) << ext;
    // OpenMesh's readers and writers pass coordinates as float: 7 significant digits, 1/1000 pixel at 16k.
    EXPECT_LT((V1 - V0).cwiseAbs().maxCoeff(), 1e-7 * 128) << ext;
    if (ext == "obj") {
      ASSERT_TRUE(r.has_vertex_texcoords2D());
      for (const auto v : r.vertices())
        EXPECT_NEAR(r.texcoord2D(v)[0], m.texcoord2D(m.vertex_handle(v.idx()))[0], 1e-7);
    }
  }
}

TEST(MeshIo, ObjCarriesTextureCoordinates) {
  test::TempDir tmp;
  write_mesh(two_triangles(), tmp.file("m.obj"));
  std::ifstream f(tmp.file("m.obj"));
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_NE(text.find("\nvt "), std::string::npos);
  EXPECT_NE(text.find("79.33333"), std::string::npos); // every digit the float has, not OpenMesh's default 6
}

TEST(MeshIo, RefusesBadPathsAndLeavesNothingBehind) {
  test::TempDir tmp;
  EXPECT_THROW(write_mesh(two_triangles(), tmp.file("m.stl")), InputError);
  EXPECT_THROW(write_mesh(two_triangles(), tmp.file("missing/dir/m.obj")), InputError);
  EXPECT_THROW(read_mesh(tmp.file("none.obj")), InputError);
  std::ofstream(tmp.file("junk.off")) << "not a mesh at all";
  EXPECT_THROW(read_mesh(tmp.file("junk.off")), InputError);
  std::ofstream(tmp.file("points.obj")) << "v 0 0 0\nv 1 0 0\n";
  EXPECT_THROW(read_mesh(tmp.file("points.obj")), InputError);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) files += e.path().filename().string()[0] == '.';
  EXPECT_EQ(files, 0) << "a temporary file was left behind";
}
