#include "retarget2d/error.h"
#include "retarget2d/mesh/mesh_mask.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

// A rectangle from (10, 10) to (x1, 30) in pixel-corner coordinates, as two triangles.
Mesh rectangle(double x1) {
  Eigen::MatrixX2d V(4, 2);
  V << 10, 10, x1, 10, x1, 30, 10, 30;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  return mesh_from_matrices(V, F);
}

} // namespace

TEST(MeshCoverage, IsTheFractionOfEachPixelTheFacesCover) {
  const cv::Mat mask = mesh_mask(rectangle(20.5)), coverage = mesh_coverage(rectangle(20.5));
  ASSERT_EQ(mask.size(), coverage.size());
  EXPECT_EQ(coverage.at<uchar>(20, 15), 255); // inside
  EXPECT_EQ(coverage.at<uchar>(20, 25), 0);   // outside
  // The column the edge halves: half, and up to a quarter more (the raster, 4 times finer, takes the
  // fine pixels its edges pass through: measured 191), never full as the mask's pixel is.
  EXPECT_GE(coverage.at<uchar>(20, 20), 128);
  EXPECT_LE(coverage.at<uchar>(20, 20), 192);
  EXPECT_LE(coverage.at<uchar>(30, 15), 64) << "the row below the bottom edge, which the mask takes whole";
  EXPECT_EQ(mask.at<uchar>(30, 15), 255);
}

TEST(MeshCoverage, RefusesAMeshOutsideImagePixels) {
  EXPECT_THROW(mesh_coverage(rectangle(-20)), InputError);
  EXPECT_THROW(mesh_coverage(rectangle(1e6)), InputError);
}
