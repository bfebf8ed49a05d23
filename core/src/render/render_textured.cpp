#include "retarget2d/render/render_textured.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace retarget2d {
namespace {

cv::Vec4d sample(const cv::Mat& tex, double x, double y) {
  x -= 0.5, y -= 0.5; // pixel centres
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  cv::Vec4d out(0, 0, 0, 0);
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int xi = std::clamp(x0 + dx, 0, tex.cols - 1), yi = std::clamp(y0 + dy, 0, tex.rows - 1);
      const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
      const cv::Vec4b p = tex.at<cv::Vec4b>(yi, xi);
      for (int c = 0; c < 4; ++c) out[c] += w * p[c];
    }
  return out;
}

} // namespace

cv::Mat render_textured(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX2d& V,
                        const Eigen::MatrixX3i& F, cv::Size canvas, const std::vector<int>& order) {
  CV_Assert(texture.type() == CV_8UC4);
  cv::Mat out(canvas, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  std::vector<int> faces = order;
  if (faces.empty())
    for (int f = 0; f < F.rows(); ++f) faces.push_back(f);
  for (const int f : faces) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    Eigen::Matrix2d E;
    E << b - a, c - a;
    const double det = E.determinant();
    if (std::abs(det) < 1e-12) continue; // collapsed: covers no pixel
    const Eigen::Matrix2d Einv = E.inverse();
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    const Eigen::Vector2d ta = T.row(F(f, 0)), tb = T.row(F(f, 1)), tc = T.row(F(f, 2));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d l = Einv * (Eigen::Vector2d(x + 0.5, y + 0.5) - a); // barycentrics of b and c
        constexpr double kEps = -1e-9; // shared edges covered by both triangles: no cracks
        if (l.x() < kEps || l.y() < kEps || l.x() + l.y() > 1 - kEps) continue;
        const Eigen::Vector2d t = ta + l.x() * (tb - ta) + l.y() * (tc - ta);
        const cv::Vec4d s = sample(texture, t.x(), t.y());
        const double alpha = s[3] / 255;
        if (alpha <= 0) continue;
        cv::Vec4b& d = out.at<cv::Vec4b>(y, x);
        const double da = d[3] / 255.0, oa = alpha + da * (1 - alpha);
        for (int k = 0; k < 3; ++k) d[k] = cv::saturate_cast<uchar>((s[k] * alpha + d[k] * da * (1 - alpha)) / oa);
        d[3] = cv::saturate_cast<uchar>(255 * oa);
      }
  }
  return out;
}

} // namespace retarget2d
