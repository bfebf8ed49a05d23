#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/render_textured.h"

#include <gtest/gtest.h>

using namespace retarget2d;

namespace {

cv::Mat gradient_texture() {
  cv::Mat t(40, 60, CV_8UC4);
  for (int y = 0; y < t.rows; ++y)
    for (int x = 0; x < t.cols; ++x) t.at<cv::Vec4b>(y, x) = cv::Vec4b(4 * x, 6 * y, 100, 255);
  return t;
}

} // namespace

TEST(RenderTextured, TheRestPoseRedrawsItsTexture) {
  const cv::Mat tex = gradient_texture();
  Eigen::MatrixX2d V(4, 2);
  V << 0, 0, 60, 0, 60, 40, 0, 40;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const cv::Mat out = render_textured(tex, V, V, F, tex.size());
  EXPECT_LE(cv::norm(out, tex, cv::NORM_INF), 1.0);
}

TEST(RenderTextured, AMovedMeshCarriesItsTextureAndLaterFacesCoverEarlierOnes) {
  const cv::Mat tex = gradient_texture();
  Eigen::MatrixX2d T(4, 2);
  T << 0, 0, 60, 0, 60, 40, 0, 40;
  const Eigen::MatrixX2d V = T.rowwise() + Eigen::RowVector2d(20, 10);
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  const cv::Mat out = render_textured(tex, T, V, F, {100, 60});
  EXPECT_EQ(out.at<cv::Vec4b>(5, 5)[3], 0); // outside: transparent
  EXPECT_LE(cv::norm(out.at<cv::Vec4b>(30, 50), tex.at<cv::Vec4b>(20, 30), cv::NORM_INF), 1.0);
  // Two triangles over the same pixels: the one drawn last shows.
  Eigen::MatrixX2d T2(6, 2), V2(6, 2);
  T2 << 0, 0, 10, 0, 0, 10, 50, 30, 59, 30, 50, 39;
  V2 << 0, 0, 10, 0, 0, 10, 0, 0, 10, 0, 0, 10;
  Eigen::MatrixX3i F2(2, 3);
  F2 << 0, 1, 2, 3, 4, 5;
  const cv::Mat both = render_textured(tex, T2, V2, F2, {20, 20}, {0, 1});
  EXPECT_GT(both.at<cv::Vec4b>(2, 2)[0], 150); // texture from x ~ 50
}

TEST(ContactSheet, LaysOutCellsWithCaptions) {
  const cv::Mat tex = gradient_texture();
  const cv::Mat sheet = contact_sheet({tex, tex, tex}, {"a", "b"}, 2, 100);
  EXPECT_EQ(sheet.type(), CV_8UC3);
  EXPECT_EQ(sheet.rows % 2, 0);
  EXPECT_GT(sheet.cols, 200);
  EXPECT_THROW(contact_sheet({}, {}, 2, 100), std::invalid_argument);
}
