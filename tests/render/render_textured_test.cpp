#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/render_textured.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <map>
#include <set>

using namespace retarget2d;

namespace {

cv::Mat gradient_texture() {
  cv::Mat t(40, 60, CV_8UC4);
  for (int y = 0; y < t.rows; ++y)
    for (int x = 0; x < t.cols; ++x) t.at<cv::Vec4b>(y, x) = cv::Vec4b(4 * x, 6 * y, 100, 255);
  return t;
}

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

void to_matrices(const std::vector<Eigen::RowVector2d>& points, const std::vector<Eigen::RowVector3i>& faces,
                 Eigen::MatrixX2d& T, Eigen::MatrixX3i& F) {
  T.resize(static_cast<Eigen::Index>(points.size()), 2);
  F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t k = 0; k < points.size(); ++k) T.row(static_cast<Eigen::Index>(k)) = points[k];
  for (size_t k = 0; k < faces.size(); ++k) F.row(static_cast<Eigen::Index>(k)) = faces[k];
}

// Two blocks of quads side by side (x 10 to 30 and 32 to 52, y 10 to 50) with a 2-pixel cut between
// them, on a picture opaque over both and the cut.
struct CutBlocks {
  Eigen::MatrixX2d T;
  Eigen::MatrixX3i F;
  cv::Mat picture;
  CutBlocks() {
    std::vector<Eigen::RowVector2d> points;
    std::vector<Eigen::RowVector3i> faces;
    for (const double x0 : {10.0, 32.0}) {
      const int base = static_cast<int>(points.size());
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) points.emplace_back(x0 + 10 * i, 10 + 20 * j);
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int a = base + 3 * j + i;
          faces.emplace_back(a, a + 1, a + 4), faces.emplace_back(a, a + 4, a + 3);
        }
    }
    to_matrices(points, faces, T, F);
    picture = cv::Mat(64, 64, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    cv::rectangle(picture, cv::Rect(10, 10, 42, 40), cv::Scalar(200, 150, 100, 255), cv::FILLED);
  }
};

// A block (x 10 to 50, y 10 to 50) of 10-pixel quads cut from its bottom edge up the middle to y = 30:
// the cut's vertices below y = 30 doubled, the left copies for the left quads.
struct NotchedBlock {
  Eigen::MatrixX2d T;
  Eigen::MatrixX3i F;
  cv::Mat picture, cut;
  NotchedBlock() {
    std::vector<Eigen::RowVector2d> points;
    std::map<std::pair<int, int>, int> left, right; // grid (i, j) -> vertex, as the left and right quads see it
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 5; ++i) {
        left[{i, j}] = right[{i, j}] = static_cast<int>(points.size());
        points.emplace_back(10 + 10 * i, 10 + 10 * j);
        if (i == 2 && j > 2) right[{i, j}] = static_cast<int>(points.size()), points.emplace_back(30, 10 + 10 * j);
      }
    std::vector<Eigen::RowVector3i> faces;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        auto& v = i < 2 ? left : right;
        const int a = v[{i, j}], b = v[{i + 1, j}], c = v[{i + 1, j + 1}], d = v[{i, j + 1}];
        faces.emplace_back(a, b, c), faces.emplace_back(a, c, d);
      }
    to_matrices(points, faces, T, F);
    picture = cv::Mat(64, 64, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    cv::rectangle(picture, cv::Rect(10, 10, 40, 40), cv::Scalar(200, 150, 100, 255), cv::FILLED);
    cut = cv::Mat::zeros(64, 64, CV_8U);
    cv::line(cut, {30, 30}, {30, 51}, cv::Scalar(255), 1);
  }
};

} // namespace

// The boundary along a cut runs from one side of its mouth up the cut and down the other; the gap it
// opens (a leg cut free of the body swinging out) is painted closed, and nothing past its mouth.
TEST(RenderTextured, TheGapACutOpensIsPaintedClosedAndNothingPastItsMouth) {
  const NotchedBlock b;
  const std::vector<std::vector<int>> runs = boundary_along(b.cut, b.T, b.F);
  ASSERT_EQ(runs.size(), 1u);
  std::set<std::pair<double, double>> along;
  for (const int v : runs[0]) along.emplace(b.T(v, 0), b.T(v, 1));
  EXPECT_EQ(runs[0].size(), 5u) << "both sides of the cut at y = 40 and 50, and its top";
  EXPECT_EQ(along, (std::set<std::pair<double, double>>{{30, 30}, {30, 40}, {30, 50}}));
  EXPECT_TRUE(boundary_along(cv::Mat::zeros(64, 64, CV_8U), b.T, b.F).empty());
  // The right half below the cut's top swings out: the cut opens into a wedge 12 pixels wide at the bottom.
  Eigen::MatrixX2d V = b.T;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const bool right = V(v, 0) > 30 || (V(v, 0) == 30 && v > 0 && b.T(v - 1, 0) == 30 && b.T(v - 1, 1) == b.T(v, 1));
    if (right && V(v, 1) > 30) V(v, 0) += 0.6 * (V(v, 1) - 30);
  }
  const cv::Size canvas(80, 64);
  const cv::Mat open = render_slit(b.picture, b.T, V, b.F, canvas, 0, 0);
  const cv::Mat closed = render_slit(b.picture, b.T, V, b.F, canvas, 0, 0, {}, {}, runs);
  const cv::Point inside(34, 46); // in the wedge
  EXPECT_EQ(open.at<cv::Vec4b>(inside)[3], 0);
  EXPECT_EQ(closed.at<cv::Vec4b>(inside)[3], 255);
  EXPECT_LT(cv::norm(cv::Vec3d(closed.at<cv::Vec4b>(inside)[0], closed.at<cv::Vec4b>(inside)[1],
                               closed.at<cv::Vec4b>(inside)[2]) - cv::Vec3d(200, 150, 100)), 2)
      << "painted from the block's colour, not the transparent canvas";
  for (int y = 54; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) EXPECT_EQ(closed.at<cv::Vec4b>(y, x)[3], 0) << x << ", " << y;
}

// The faces along the cut are beside a slit, the faces along the outline are not.
TEST(RenderTextured, SlitFacesAreTheOnesAlongACutThroughThePicture) {
  const CutBlocks b;
  const Eigen::MatrixX2d& T = b.T;
  const Eigen::MatrixX3i& F = b.F;
  const cv::Mat& picture = b.picture;
  const std::vector<bool> slit = slit_faces(picture, T, F);
  // The cut's own vertices are the middle ones of its two sides (at its ends, the outline turns: the corners
  // look out past the picture).
  int beside = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    bool by_cut = false;
    for (int k = 0; k < 3; ++k)
      by_cut = by_cut || ((T(F(f, k), 0) == 30 || T(F(f, k), 0) == 32) && T(F(f, k), 1) == 30);
    EXPECT_EQ(slit[static_cast<size_t>(f)], by_cut) << "face " << f;
    beside += by_cut;
  }
  EXPECT_EQ(beside, 6);
}

// A slit barely open is closed, painted from its sides; one opened wide shows the background between
// the two edges the mesh draws, with nothing of either side poking into it.
TEST(RenderTextured, ASlitBarelyOpenIsClosedAndOneOpenedWideShowsItsEdges) {
  const CutBlocks b;
  const cv::Size canvas(100, 64);
  Eigen::MatrixX2d V = b.T;
  for (Eigen::Index v = 9; v < V.rows(); ++v) V(v, 0) += 2; // the right block: the cut 4 pixels wide
  cv::Mat out = render_slit(b.picture, b.T, V, b.F, canvas, 8, 0);
  for (int y = 12; y < 48; ++y)
    for (int x = 30; x < 34; ++x) EXPECT_EQ(out.at<cv::Vec4b>(y, x)[3], 255) << x << ", " << y;
  EXPECT_EQ(out.at<cv::Vec4b>(30, 5)[3], 0) << "the outline stays where it is";
  for (Eigen::Index v = 9; v < V.rows(); ++v) V(v, 0) += 28; // now 32 pixels wide
  out = render_slit(b.picture, b.T, V, b.F, canvas, 8, 0);
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 31; x < 61; ++x) EXPECT_EQ(out.at<cv::Vec4b>(y, x)[3], 0) << x << ", " << y;
  EXPECT_EQ(out.at<cv::Vec4b>(30, 29)[3], 255);
  EXPECT_EQ(out.at<cv::Vec4b>(30, 62)[3], 255);
}

TEST(ContactSheet, LaysOutCellsWithCaptions) {
  const cv::Mat tex = gradient_texture();
  const cv::Mat sheet = contact_sheet({tex, tex, tex}, {"a", "b"}, 2, 100);
  EXPECT_EQ(sheet.type(), CV_8UC3);
  EXPECT_EQ(sheet.rows % 2, 0);
  EXPECT_GT(sheet.cols, 200);
  EXPECT_THROW(contact_sheet({}, {}, 2, 100), std::invalid_argument);
}

TEST(ContactSheet, ALongCaptionStaysInItsCell) {
  const cv::Mat white(50, 50, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Mat sheet = contact_sheet({white, white}, {"mpeg7/horse-1.gif > mpeg7/camel-1.gif 3/4", ""}, 2, 100);
  ASSERT_EQ(sheet.cols % 2, 0);
  const cv::Mat left = sheet.colRange(0, sheet.cols / 2), right = sheet.colRange(sheet.cols / 2, sheet.cols);
  cv::Mat gray;
  cv::cvtColor(left, gray, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(gray < 128), 0) << "the caption is drawn";
  cv::cvtColor(right, gray, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(gray < 250), 0) << "and does not run into the next cell";
}
