// The image-to-mesh stage on real drawings nobody on the project made (../shared/data).
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/mesh/mesh_quality.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace retarget2d;

namespace {

void expect_good_mesh(const std::string& path, int wanted) {
  MeshOptions opt;
  opt.triangles = wanted;
  const ImageMesh m = mesh_from_image(path, opt);
  const MeshQuality q = mesh_quality(m.mesh, 20.0);
  const std::string name = std::filesystem::path(path).filename().string();
  EXPECT_EQ(q.components, 1) << name;
  EXPECT_TRUE(q.manifold) << name;
  EXPECT_EQ(q.inverted, 0) << name;
  EXPECT_EQ(q.boundary_loops, static_cast<int>(m.outline.loops.size())) << name;
  EXPECT_LE(q.below_min_angle, 0.01 * q.triangles) << name << ": " << q.below_min_angle << " of " << q.triangles;
  EXPECT_NEAR(q.area / m.foreground.area, 1.0, 0.02) << name;
  EXPECT_NEAR(q.triangles, wanted, 0.15 * wanted) << name;
}

std::vector<std::string> mpeg7_files(const std::string& data) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(data + "/silhouettes/mpeg7"))
    if (e.path().extension() == ".gif") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace

TEST(RealData, GlidHorseAndDeer) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  for (const char* animal : {"horse", "deer"})
    for (int wanted : {500, 5000}) expect_good_mesh(data + "/characters/glid/" + animal + "/image.png", wanted);
}

TEST(RealData, EveryMpeg7Silhouette) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const auto files = mpeg7_files(data);
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) expect_good_mesh(f, 500);
}

TEST(RealData, SumnerGallopBasePoseImages) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  for (const char* animal : {"horse", "camel"})
    expect_good_mesh(data + "/motion/sumner_gallop_2d/" + animal + "/image.png", 500);
}
