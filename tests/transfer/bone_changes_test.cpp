#include "retarget2d/transfer/bone_changes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace retarget2d;

TEST(BoneChanges, ARotatedAndStretchedBone) {
  Eigen::MatrixX2d base(3, 2), frame(3, 2);
  base << 0, 0, 10, 0, 10, 5; // bone 0 along +x, bone 1 along +y
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.5).toRotationMatrix();
  frame.row(0) = base.row(0);
  frame.row(1) = (R * Eigen::Vector2d(15, 0)).transpose();               // turned by 0.5 and 1.5 times as long
  frame.row(2) = frame.row(1) + (R * Eigen::Vector2d(0, 5)).transpose(); // turned with it, same length
  const Eigen::MatrixX2i bones = (Eigen::MatrixX2i(2, 2) << 0, 1, 1, 2).finished();
  const auto one = bone_changes(base, frame, bones);
  EXPECT_NEAR(one[0].theta, 0.5, 1e-12);
  EXPECT_NEAR(one[0].alpha, 1.5, 1e-12);
  // The matrix maps the base bone onto the frame's bone, and scales nothing across it with beta = one.
  EXPECT_LT((one[0].M * Eigen::Vector2d(10, 0) - (frame.row(1) - frame.row(0)).transpose()).norm(), 1e-9);
  EXPECT_LT((one[0].M * Eigen::Vector2d(0, 1) - R * Eigen::Vector2d(0, 1)).norm(), 1e-12);
  EXPECT_NEAR(one[1].alpha, 1, 1e-12);
  EXPECT_LT((one[1].M - R).norm(), 1e-12);
  // beta = alpha scales across the bone too; a number scales by that number.
  const auto alpha = bone_changes(base, frame, bones, {Beta::Alpha, 0});
  EXPECT_LT((alpha[0].M - 1.5 * R).norm(), 1e-12);
  const auto two = bone_changes(base, frame, bones, {Beta::Number, 2});
  EXPECT_LT((two[0].M * Eigen::Vector2d(0, 1) - 2 * (R * Eigen::Vector2d(0, 1))).norm(), 1e-12);
}
