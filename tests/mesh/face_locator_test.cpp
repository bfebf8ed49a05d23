#include "retarget2d/mesh/face_locator.h"

#include <gtest/gtest.h>

using namespace retarget2d;

// A point inside is found in its triangle and carried with it; one outside gets the nearest triangle.
TEST(FaceLocator, FindsTheTriangleUnderAPointAndCarriesThePoint) {
  Eigen::MatrixX2d V(4, 2);
  V << 0, 0, 10, 0, 10, 10, 0, 10;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const FaceLocator locator(V, F);
  const FaceLocator::Hit below = locator.locate({7, 2}), above = locator.locate({2, 7});
  EXPECT_EQ(below.face, 0);
  EXPECT_EQ(above.face, 1);
  EXPECT_EQ(below.distance, 0);
  EXPECT_NEAR(below.bary.sum(), 1, 1e-12);
  EXPECT_TRUE(locator.carried(below, V).isApprox(Eigen::Vector2d(7, 2)));
  // Stretched twice as wide and moved up by 5: the point goes with its triangle.
  Eigen::MatrixX2d moved = V;
  moved.col(0) *= 2;
  moved.col(1).array() += 5;
  EXPECT_TRUE(locator.carried(below, moved).isApprox(Eigen::Vector2d(14, 7)));
  const FaceLocator::Hit outside = locator.locate({15, 3});
  EXPECT_EQ(outside.face, 0);
  EXPECT_NEAR(outside.distance, 5, 1e-9);
}
