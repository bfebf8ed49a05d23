#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/transfer/target_from_image.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

using namespace retarget2d;

// The frames' texture is the drawing, transparent off the character: a drawing with its own alpha keeps
// it; a silhouette on a coloured background (white on black, as MPEG-7's) gets its foreground as alpha, so
// the black around it does not come into the frames where they sample just outside the outline, and a
// flat white one is shown mid grey (white frames would not show on white); the caller's image is not touched.
TEST(TargetFromImage, TheTextureIsTransparentOffTheCharacter) {
  const DrawnCharacter c = draw_character(animal_anatomy("camel"), 700);
  const TargetCharacter drawn = target_from_image(Image{c.image, true}, "camel");
  ASSERT_EQ(drawn.texture.size(), c.image.size());
  EXPECT_EQ(cv::norm(drawn.texture, c.image, cv::NORM_INF), 0);

  cv::Mat alpha, silhouette(c.image.size(), CV_8UC4, cv::Scalar(0, 0, 0, 255));
  cv::extractChannel(c.image, alpha, 3);
  silhouette.setTo(cv::Scalar(255, 255, 255, 255), alpha > 127);
  const TargetCharacter flat = target_from_image(Image{silhouette, false}, "silhouette");
  ASSERT_EQ(flat.texture.type(), CV_8UC4);
  cv::Mat out;
  cv::extractChannel(flat.texture, out, 3);
  // Inside (a pixel well within the mask) opaque, far outside transparent, the colours as drawn.
  cv::Mat inside;
  cv::erode(alpha > 127, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
  cv::Mat outside;
  cv::dilate(alpha > 127, outside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 9}));
  outside = ~outside;
  double lo = 0, hi = 0;
  cv::minMaxLoc(out, nullptr, &hi, nullptr, nullptr, outside);
  EXPECT_EQ(hi, 0) << "alpha off the character";
  cv::minMaxLoc(out, &lo, nullptr, nullptr, nullptr, inside);
  EXPECT_EQ(lo, 255) << "alpha on the character";
  cv::Mat grey;
  cv::inRange(flat.texture, cv::Scalar(128, 128, 128, 255), cv::Scalar(128, 128, 128, 255), grey);
  EXPECT_EQ(cv::countNonZero(inside & ~grey), 0) << "a white silhouette is shown grey";
  cv::Mat given;
  cv::extractChannel(silhouette, given, 3);
  EXPECT_EQ(cv::countNonZero(given), static_cast<int>(given.total())) << "the caller's image kept its alpha";

  // A silhouette in any other flat colour keeps it: dark red on white.
  cv::Mat red(c.image.size(), CV_8UC4, cv::Scalar(255, 255, 255, 255));
  red.setTo(cv::Scalar(30, 20, 160, 255), alpha > 127);
  const TargetCharacter kept = target_from_image(Image{red, false}, "red");
  std::vector<cv::Mat> a, b;
  cv::split(kept.texture, a), cv::split(red, b);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(cv::norm(a[k], b[k], cv::NORM_INF), 0);
}
