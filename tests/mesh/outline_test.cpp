#include "retarget2d/error.h"
#include "retarget2d/mesh/outline.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

using namespace retarget2d;

namespace {

cv::Mat square_with_hole() {
  cv::Mat m(120, 140, CV_8U, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(10, 20, 100, 80), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(40, 40, 30, 20), 0, cv::FILLED);
  return m;
}

double polygon_area(const Outline& o) {
  double a = 0;
  for (const auto& loop : o.loops) a += signed_area(loop);
  return a;
}

} // namespace

TEST(Outline, FollowsPixelEdgesSoAreaEqualsPixelCount) {
  const Outline o = outline_from_mask(square_with_hole(), 0.35);
  ASSERT_EQ(o.loops.size(), 2u);
  EXPECT_GT(signed_area(o.loops[0]), 0); // outer counter-clockwise
  EXPECT_LT(signed_area(o.loops[1]), 0); // hole clockwise
  EXPECT_NEAR(polygon_area(o), 100 * 80 - 30 * 20, 2.0);
  // The outer corners sit on pixel corners: x from 10 to 110.
  EXPECT_NEAR(o.loops[0].col(0).minCoeff(), 10, 1e-6);
  EXPECT_NEAR(o.loops[0].col(0).maxCoeff(), 110, 1e-6);
}

TEST(Outline, SmoothShapeAreaWithinAFractionOfAPercent) {
  for (int r : {15, 60, 240}) {
    cv::Mat m(2 * r + 20, 2 * r + 20, CV_8U, cv::Scalar(0));
    cv::circle(m, {r + 10, r + 10}, r, 255, cv::FILLED);
    const double pixels = cv::countNonZero(m);
    const Outline o = outline_from_mask(m, 0.002 * 2 * r);
    EXPECT_NEAR(polygon_area(o) / pixels, 1.0, 0.01) << "radius " << r;
  }
}

TEST(Outline, TolerancesCoarsenThePolygon) {
  cv::Mat gray;
  cv::cvtColor(test::quadruped(600, cv::Scalar::all(255), cv::Scalar::all(0)), gray, cv::COLOR_BGR2GRAY);
  const Outline fine = outline_from_mask(gray > 127, 0.5), coarse = outline_from_mask(gray > 127, 4);
  EXPECT_GT(fine.loops[0].rows(), 2 * coarse.loops[0].rows());
  EXPECT_TRUE(loops_are_simple(coarse.loops));
}

TEST(Outline, NarrowGapsStaySimple) {
  // Two legs one pixel apart: a coarse tolerance would merge their outlines; the tracer backs off.
  cv::Mat m(200, 200, CV_8U, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(20, 20, 160, 60), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(60, 80, 20, 100), 255, cv::FILLED);
  cv::rectangle(m, cv::Rect(81, 80, 20, 100), 255, cv::FILLED);
  const Outline o = outline_from_mask(m, 8);
  EXPECT_TRUE(loops_are_simple(o.loops));
  EXPECT_NEAR(polygon_area(o), cv::countNonZero(m), 0.02 * cv::countNonZero(m));
}

TEST(Outline, OnePixelSpursAreOpenedAway) {
  cv::Mat m(100, 100, CV_8U, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(20, 20, 50, 50), 255, cv::FILLED);
  cv::line(m, {70, 45}, {95, 45}, 255, 1); // a hair
  const Outline o = outline_from_mask(m, 1.0);
  EXPECT_TRUE(loops_are_simple(o.loops));
  EXPECT_NEAR(polygon_area(o), 2500, 60);
}

TEST(LoopsAreSimple, DetectsCrossingsTouchesAndFolds) {
  Eigen::MatrixX2d square(4, 2), bowtie(4, 2), fold(4, 2);
  square << 0, 0, 1, 0, 1, 1, 0, 1;
  bowtie << 0, 0, 1, 1, 1, 0, 0, 1;
  fold << 0, 0, 2, 0, 1, 0, 1, 1;
  EXPECT_TRUE(loops_are_simple({square}));
  EXPECT_FALSE(loops_are_simple({bowtie}));
  EXPECT_FALSE(loops_are_simple({fold}));
  Eigen::MatrixX2d inner(4, 2), touching(4, 2);
  inner << 0.25, 0.25, 0.25, 0.75, 0.75, 0.75, 0.75, 0.25;
  touching << 0, 0.25, 0.25, 0.75, 0.75, 0.75, 0.75, 0.25;
  EXPECT_TRUE(loops_are_simple({square, inner}));
  EXPECT_FALSE(loops_are_simple({square, touching}));
}
