#include "retarget2d/mesh/mesh.h"
#include "retarget2d/render/mesh_overlay.h"

#include <gtest/gtest.h>

using namespace retarget2d;

TEST(MeshOverlay, DrawsBoundaryRedAndSliversOrangeAtTheAskedSize) {
  Eigen::MatrixX2d V(4, 2);
  V << 10, 10, 90, 10, 90, 50, 10, 12; // the second triangle is a sliver
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const Mesh mesh = mesh_from_matrices(V, F);
  cv::Mat image(60, 100, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  const cv::Mat pic = mesh_overlay(image, mesh, 20.7, 500);
  EXPECT_EQ(pic.cols, 500);
  EXPECT_EQ(pic.rows, 300);
  auto count = [&](const cv::Scalar& lo, const cv::Scalar& hi) {
    cv::Mat m;
    cv::inRange(pic, lo, hi, m);
    return cv::countNonZero(m);
  };
  EXPECT_GT(count({0, 0, 180}, {90, 90, 255}), 400);    // red boundary, 5x scale
  EXPECT_GT(count({0, 120, 220}, {40, 180, 255}), 200); // the orange sliver
  // The transparent image shows as a light checkerboard.
  const cv::Vec3b corner = pic.at<cv::Vec3b>(0, 0);
  EXPECT_GE(corner[0], 230);
}
