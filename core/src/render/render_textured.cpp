#include "retarget2d/render/render_textured.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>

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

void fill_small_holes(cv::Mat& bgra, double max_area) {
  std::vector<cv::Mat> channels;
  cv::split(bgra, channels);
  const cv::Mat empty = channels[3] < 128;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(empty, labels, stats, centroids, 4, CV_32S);
  std::vector<uchar> small(static_cast<size_t>(n), 0); // per component: a hole to paint
  for (int i = 1; i < n; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const bool border = x == 0 || y == 0 || x + w == bgra.cols || y + h == bgra.rows;
    small[static_cast<size_t>(i)] = !border && stats.at<int>(i, cv::CC_STAT_AREA) <= max_area ? 255 : 0;
  }
  cv::Mat holes(bgra.size(), CV_8U);
  for (int y = 0; y < bgra.rows; ++y)
    for (int x = 0; x < bgra.cols; ++x) holes.at<uchar>(y, x) = small[static_cast<size_t>(labels.at<int>(y, x))];
  if (cv::countNonZero(holes) == 0) return;
  // Grow inwards from the rim: each pass gives the hole pixels touching painted ones their painted
  // neighbours' mean colour.
  std::vector<cv::Point> left;
  cv::findNonZero(holes, left);
  while (!left.empty()) {
    std::vector<std::pair<cv::Point, cv::Vec4b>> painted;
    std::vector<cv::Point> still;
    for (const cv::Point& p : left) {
      cv::Vec4i sum(0, 0, 0, 0);
      int count = 0;
      for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
        const cv::Point q = p + d;
        if (q.x < 0 || q.y < 0 || q.x >= bgra.cols || q.y >= bgra.rows || holes.at<uchar>(q)) continue;
        const cv::Vec4b c = bgra.at<cv::Vec4b>(q);
        sum += cv::Vec4i(c[0], c[1], c[2], c[3]), ++count;
      }
      if (count == 0) {
        still.push_back(p);
        continue;
      }
      painted.emplace_back(p, cv::Vec4b(static_cast<uchar>(sum[0] / count), static_cast<uchar>(sum[1] / count),
                                        static_cast<uchar>(sum[2] / count), 255));
    }
    if (painted.empty()) break;
    for (const auto& [p, c] : painted) bgra.at<cv::Vec4b>(p) = c, holes.at<uchar>(p) = 0;
    left.swap(still);
  }
}

std::vector<bool> slit_faces(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX3i& F) {
  // Boundary edges (used by one face), each with the face's orientation: the outside is on its right
  // for a counter-clockwise face.
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<Eigen::Vector2d> normal(static_cast<size_t>(T.rows()), Eigen::Vector2d::Zero());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d e1 = T.row(F(f, 1)) - T.row(F(f, 0)), e2 = T.row(F(f, 2)) - T.row(F(f, 0));
    const double turn = e1.x() * e2.y() - e1.y() * e2.x() > 0 ? 1 : -1;
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (uses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      const Eigen::Vector2d d = T.row(b) - T.row(a);
      const Eigen::Vector2d out = turn * Eigen::Vector2d(d.y(), -d.x());
      normal[static_cast<size_t>(a)] += out, normal[static_cast<size_t>(b)] += out;
    }
  }
  // A boundary vertex is on a slit when the drawing goes on past it (opaque three pixels out).
  std::vector<bool> slit(static_cast<size_t>(T.rows()), false);
  for (Eigen::Index v = 0; v < T.rows(); ++v) {
    const Eigen::Vector2d n = normal[static_cast<size_t>(v)];
    if (n.norm() <= 0) continue;
    const Eigen::Vector2d p = T.row(v).transpose() + 3 * n.normalized();
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    slit[static_cast<size_t>(v)] =
        x >= 0 && y >= 0 && x < texture.cols && y < texture.rows && texture.at<cv::Vec4b>(y, x)[3] > 127;
  }
  std::vector<bool> out(static_cast<size_t>(F.rows()), false);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      out[static_cast<size_t>(f)] = out[static_cast<size_t>(f)] || slit[static_cast<size_t>(F(f, k))];
  return out;
}

cv::Mat render_slit(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX2d& V,
                    const Eigen::MatrixX3i& F, cv::Size canvas, double grow, double pinhole,
                    const std::vector<int>& order, const std::vector<bool>& given) {
  const std::vector<bool> beside = given.empty() ? slit_faces(texture, T, F) : given;
  // Front to back, so that where a slit opens the leg behind shows in the gap rather than the one in front
  // spilling its outline stroke into it.
  std::vector<int> back = order;
  if (back.empty())
    for (int f = 0; f < F.rows(); ++f) back.push_back(f);
  std::reverse(back.begin(), back.end());
  std::vector<int> grown;
  for (const int f : back)
    if (beside[static_cast<size_t>(f)]) grown.push_back(f);
  // Each grown face with corners of its own, stretching its own texture.
  const Eigen::Index n = static_cast<Eigen::Index>(grown.size());
  Eigen::MatrixX2d V3(3 * n, 2), T3(3 * n, 2);
  Eigen::MatrixX3i F3(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int f = grown[static_cast<size_t>(i)];
    const Eigen::RowVector2d c = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
    double reach = std::numeric_limits<double>::infinity(); // centroid to the nearest vertex
    for (int k = 0; k < 3; ++k) reach = std::min(reach, (V.row(F(f, k)) - c).norm());
    const double scale = reach > 1e-9 ? 1 + grow / reach : 1;
    for (int k = 0; k < 3; ++k) {
      V3.row(3 * i + k) = c + scale * (V.row(F(f, k)) - c);
      T3.row(3 * i + k) = T.row(F(f, k));
      F3(i, k) = static_cast<int>(3 * i + k);
    }
  }
  cv::Mat out = render_textured(texture, T3, V3, F3, canvas); // in `grown` order
  const cv::Mat top = render_textured(texture, T, V, F, canvas, order);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const cv::Vec4b a = top.at<cv::Vec4b>(y, x);
      cv::Vec4b& b = out.at<cv::Vec4b>(y, x);
      const int alpha = a[3];
      for (int k = 0; k < 3; ++k) b[k] = static_cast<uchar>((a[k] * alpha + b[k] * (255 - alpha)) / 255);
      b[3] = static_cast<uchar>(alpha + b[3] * (255 - alpha) / 255);
    }
  fill_small_holes(out, pinhole);
  return out;
}

} // namespace retarget2d
