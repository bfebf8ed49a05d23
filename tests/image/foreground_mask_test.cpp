#include "retarget2d/error.h"
#include "retarget2d/image/foreground_mask.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <iostream>

using namespace retarget2d;

namespace {

Image opaque(const cv::Mat& bgr) {
  Image im;
  cv::cvtColor(bgr, im.bgra, cv::COLOR_BGR2BGRA);
  return im;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / cv::countNonZero(a | b);
}

cv::Mat truth(int width) {
  cv::Mat gray;
  cv::cvtColor(test::quadruped(width, cv::Scalar::all(255), cv::Scalar::all(0)), gray, cv::COLOR_BGR2GRAY);
  return gray > 127;
}

} // namespace

TEST(ForegroundMask, BlackOnWhiteAndWhiteOnBlackGiveTheSameSilhouette) {
  const cv::Mat expected = truth(300);
  const ForegroundMask dark = foreground_mask(opaque(test::quadruped(300, cv::Scalar::all(0), cv::Scalar::all(255))));
  const ForegroundMask light = foreground_mask(opaque(test::quadruped(300, cv::Scalar::all(255), cv::Scalar::all(0))));
  EXPECT_EQ(dark.source, ForegroundMask::Source::Colour);
  EXPECT_GT(iou(dark.mask, expected), 0.999);
  EXPECT_GT(iou(light.mask, expected), 0.999);
}

TEST(ForegroundMask, ColouredCharacterOnColouredBackground) {
  const ForegroundMask m =
      foreground_mask(opaque(test::quadruped(300, cv::Scalar(40, 90, 200), cv::Scalar(90, 200, 110))));
  EXPECT_GT(iou(m.mask, truth(300)), 0.999);
}

TEST(ForegroundMask, SurvivesJpegNoise) {
  test::TempDir tmp;
  ASSERT_TRUE(cv::imwrite(tmp.file("q.jpg"), test::quadruped(400, cv::Scalar(30, 30, 30), cv::Scalar(245, 245, 245)),
                          {cv::IMWRITE_JPEG_QUALITY, 60}));
  const ForegroundMask m = foreground_mask(read_image(tmp.file("q.jpg")));
  EXPECT_GT(iou(m.mask, truth(400)), 0.98);
}

TEST(ForegroundMask, CoverageIsTheAlphaAlongTheOutlineAndTheMaskElsewhere) {
  cv::Mat bgra(100, 120, CV_8UC4, cv::Scalar(255, 255, 255, 0));
  cv::circle(bgra, {60, 50}, 30, cv::Scalar(90, 90, 90, 255), cv::FILLED, cv::LINE_AA); // an antialiased edge
  cv::circle(bgra, {60, 50}, 4, cv::Scalar(90, 90, 90, 0), cv::FILLED);                 // an eye: a hole filled
  bgra.at<cv::Vec4b>(5, 5) = cv::Vec4b(90, 90, 90, 200);                                // a speck off the body
  const ForegroundMask m = foreground_mask(Image{bgra, true});
  ASSERT_EQ(m.source, ForegroundMask::Source::Alpha);
  cv::Mat alpha;
  cv::extractChannel(bgra, alpha, 3);
  int partial = 0;
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) {
      const uchar c = m.coverage.at<uchar>(y, x), a = alpha.at<uchar>(y, x), k = m.mask.at<uchar>(y, x);
      const double r = std::hypot(x - 60, y - 50);
      if (r < 28 || r > 32) {
        EXPECT_EQ(c, k) << x << " " << y; // the filled eye inside, the speck and the background outside
      } else {
        EXPECT_EQ(c, a) << x << " " << y;
        partial += c > 0 && c < 255;
      }
    }
  EXPECT_GT(partial, 100); // the rim's partial coverage, which the mask rounds to 0 or 255
}

TEST(ForegroundMask, UsesMeaningfulAlphaAndIgnoresOpaqueAlpha) {
  cv::Mat bgra(100, 120, CV_8UC4, cv::Scalar(255, 255, 255, 0));
  cv::circle(bgra, {60, 50}, 30, cv::Scalar(255, 255, 255, 255), cv::FILLED); // white on white: only alpha tells
  Image im{bgra, true};
  ForegroundMask m = foreground_mask(im);
  EXPECT_EQ(m.source, ForegroundMask::Source::Alpha);
  EXPECT_NEAR(m.area, M_PI * 30 * 30, 0.03 * M_PI * 30 * 30);

  cv::Mat solid(100, 120, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  cv::circle(solid, {60, 50}, 30, cv::Scalar(0, 0, 0, 255), cv::FILLED);
  m = foreground_mask(Image{solid, true});
  EXPECT_EQ(m.source, ForegroundMask::Source::Colour);
  EXPECT_NEAR(m.area, M_PI * 30 * 30, 0.03 * M_PI * 30 * 30);
}

TEST(ForegroundMask, KeepsLargestComponentFillsSmallHolesKeepsLargeOnes) {
  cv::Mat img(200, 300, CV_8UC3, cv::Scalar::all(255));
  cv::rectangle(img, cv::Rect(20, 20, 200, 150), cv::Scalar::all(0), cv::FILLED);
  cv::circle(img, {60, 60}, 3, cv::Scalar::all(255), cv::FILLED);    // an eye: filled
  cv::circle(img, {150, 100}, 30, cv::Scalar::all(255), cv::FILLED); // a real hole: kept
  cv::circle(img, {270, 180}, 8, cv::Scalar::all(0), cv::FILLED);    // a speck: dropped
  const ForegroundMask m = foreground_mask(opaque(img));
  EXPECT_EQ(m.holes_filled, 1);
  EXPECT_EQ(m.holes_kept, 1);
  EXPECT_EQ(m.mask.at<uchar>(60, 60), 255);
  EXPECT_EQ(m.mask.at<uchar>(100, 150), 0);
  EXPECT_EQ(m.mask.at<uchar>(180, 270), 0);
  EXPECT_FALSE(m.touches_border);
}

TEST(ForegroundMask, FlagsACharacterTouchingTheBorder) {
  cv::Mat img(100, 100, CV_8UC3, cv::Scalar::all(255));
  cv::rectangle(img, cv::Rect(30, 30, 40, 70), cv::Scalar::all(0), cv::FILLED); // stands on the bottom edge
  EXPECT_TRUE(foreground_mask(opaque(img)).touches_border);
}

TEST(ForegroundMask, RefusesImagesWithNoForegroundOrNothingElse) {
  const cv::Mat blank(80, 80, CV_8UC3, cv::Scalar(120, 130, 140));
  EXPECT_THROW(foreground_mask(opaque(blank)), InputError);
  cv::Mat transparent(80, 80, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  EXPECT_THROW(foreground_mask(Image{transparent, true}), InputError);
  cv::Mat full(80, 80, CV_8UC4, cv::Scalar(0, 0, 0, 255));
  full.at<cv::Vec4b>(0, 0)[3] = 0;
  for (int i = 0; i < 10; ++i) full.at<cv::Vec4b>(0, i)[3] = 0;
  EXPECT_THROW(foreground_mask(Image{full, true}), InputError);
}

// A character drawn in strokes on paper (a child's drawing): its silhouette is what the strokes enclose,
// even where the pen went light and where a stroke stops short of the next.
TEST(ForegroundMask, ALineDrawingIsTheRegionItsStrokesEnclose) {
  const cv::Mat filled = truth(400);
  cv::Mat edge;
  cv::morphologyEx(filled, edge, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  cv::Mat paper(filled.size(), CV_8UC3, cv::Scalar(225, 235, 240));
  paper.setTo(cv::Scalar(120, 90, 200), edge);
  const cv::Rect light(0, 0, paper.cols / 3, paper.rows), gap(paper.cols / 2, 0, 2, paper.rows);
  paper(light).setTo(cv::Scalar(185, 175, 225), edge(light)); // a lighter pen on the left
  paper(gap).setTo(cv::Scalar(225, 235, 240));                // strokes broken along one column
  const ForegroundMask m = foreground_mask(opaque(paper));
  EXPECT_EQ(m.source, ForegroundMask::Source::Strokes);
  // Measured 0.948: the silhouette takes in the strokes, which straddle the true outline.
  EXPECT_GT(iou(m.mask, filled), 0.93);
}

TEST(ForegroundMask, TheAnimatedDrawingsChildsDrawingGivesItsOwnMask) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const std::string dir = data + "/animated_drawings/characters/char6/";
  const ForegroundMask m = foreground_mask(read_image(dir + "texture.png"));
  const cv::Mat given = cv::imread(dir + "mask.png", cv::IMREAD_GRAYSCALE) > 127;
  EXPECT_EQ(m.source, ForegroundMask::Source::Strokes);
  std::cout << "char6 strokes against its mask.png: IoU " << iou(m.mask, given) << "\n";
  EXPECT_GT(iou(m.mask, given), 0.9); // measured 0.957
}
