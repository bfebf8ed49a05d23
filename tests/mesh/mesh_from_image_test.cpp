#include "retarget2d/error.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/mesh/mesh_quality.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace retarget2d;

namespace {

ForegroundMask quadruped_mask(int width) {
  Image im;
  cv::cvtColor(test::quadruped(width, cv::Scalar::all(0), cv::Scalar::all(255)), im.bgra, cv::COLOR_BGR2BGRA);
  return foreground_mask(im);
}

} // namespace

class MeshFromForeground : public ::testing::TestWithParam<int> {};

TEST_P(MeshFromForeground, MeetsTheCountWithQualityAndCoverage) {
  const int wanted = GetParam();
  const ForegroundMask fg = quadruped_mask(800);
  MeshOptions opt;
  opt.triangles = wanted;
  const ImageMesh m = mesh_from_foreground(fg, fg.mask.cols, fg.mask.rows, opt);
  const MeshQuality q = mesh_quality(m.mesh, opt.min_angle);
  EXPECT_NEAR(q.triangles, wanted, 0.15 * wanted);
  EXPECT_EQ(q.components, 1);
  EXPECT_EQ(q.boundary_loops, static_cast<int>(m.outline.loops.size()));
  EXPECT_TRUE(q.manifold);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_LE(q.below_min_angle, 0.01 * q.triangles);
  // A 100-triangle outline is coarse enough to cut 2 % off convex parts; from the paper's 500 up it is within 2 %.
  EXPECT_NEAR(q.area / fg.area, 1.0, wanted < 500 ? 0.03 : 0.02);
}

INSTANTIATE_TEST_SUITE_P(Counts, MeshFromForeground, ::testing::Values(100, 500, 2000, 30000));

TEST(MeshFromImage, TextureCoordinatesMapVerticesBackOntoTheImage) {
  test::TempDir tmp;
  const cv::Mat img = test::quadruped(400, cv::Scalar(0, 0, 255), cv::Scalar::all(255));
  ASSERT_TRUE(cv::imwrite(tmp.file("q.png"), img));
  const ImageMesh m = mesh_from_image(tmp.file("q.png"));
  ASSERT_TRUE(m.mesh.has_vertex_texcoords2D());
  for (const auto v : m.mesh.vertices()) {
    const auto uv = m.mesh.texcoord2D(v);
    const auto& p = m.mesh.point(v);
    EXPECT_NEAR(uv[0] * img.cols, p[0], 1e-9);
    EXPECT_NEAR((1 - uv[1]) * img.rows, p[1], 1e-9);
    EXPECT_EQ(p[2], 0.0);
  }
}

TEST(MeshFromImage, ResolutionDoesNotChangeTheMeshMuch) {
  // The tolerance and edge bound are relative to the character: the same drawing at two sizes gives the
  // same number of triangles to within the count tolerance.
  const ForegroundMask small = quadruped_mask(300), large = quadruped_mask(1200);
  const ImageMesh a = mesh_from_foreground(small, small.mask.cols, small.mask.rows, {});
  const ImageMesh b = mesh_from_foreground(large, large.mask.cols, large.mask.rows, {});
  EXPECT_NEAR(a.max_edge * 4, b.max_edge, 0.15 * b.max_edge);
}

TEST(MeshFromImage, ErrorsNameTheFile) {
  test::TempDir tmp;
  ASSERT_TRUE(cv::imwrite(tmp.file("blank.png"), cv::Mat(50, 50, CV_8UC3, cv::Scalar::all(255))));
  try {
    mesh_from_image(tmp.file("blank.png"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(tmp.file("blank.png") + ": no foreground", 0), 0u) << e.what();
  }
}
