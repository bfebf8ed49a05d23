#include "retarget2d/render/render_textured.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core/utility.hpp>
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

// Paints the pixels flagged in `holes` (CV_8U, changed) from their unflagged opaque neighbours, growing
// inwards from the rim: each pass gives the flagged pixels touching painted ones their painted neighbours'
// mean colour. The transparent canvas around a gap open to it lends no colour (it darkened the rim).
void paint_from_rim(cv::Mat& bgra, cv::Mat& holes) {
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
        if (c[3] < 128) continue;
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

// The mesh's boundary edges (used by one face), each as its face runs it.
struct BoundaryEdge {
  int a = 0, b = 0;
  Eigen::Index face = 0;
};
std::vector<BoundaryEdge> boundary_edges(const Eigen::MatrixX3i& F) {
  std::map<std::pair<int, int>, int> uses;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(F(f, k), F(f, (k + 1) % 3))];
  std::vector<BoundaryEdge> out;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (uses[std::minmax(F(f, k), F(f, (k + 1) % 3))] == 1) out.push_back({F(f, k), F(f, (k + 1) % 3), f});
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
  struct Face {
    Eigen::Vector2d a, ta, tb, tc;
    Eigen::Matrix2d inverse; // position - a -> barycentrics of b and c
    int x0, x1, y0, y1;      // pixels its box covers on the canvas
  };
  std::vector<Face> drawn; // in drawing order, collapsed ones left out (they cover no pixel)
  for (const int f : faces) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    Eigen::Matrix2d E;
    E << b - a, c - a;
    if (std::abs(E.determinant()) < 1e-12) continue;
    drawn.push_back({a, T.row(F(f, 0)), T.row(F(f, 1)), T.row(F(f, 2)), E.inverse(),
                     std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()})))),
                     std::min(canvas.width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()})))),
                     std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()})))),
                     std::min(canvas.height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))))});
  }
  // Bands of rows in parallel, each drawing every face in order over its own rows: the same pixels, in the
  // same order, as one pass.
  const int bands = std::clamp(4 * cv::getNumThreads(), 1, std::max(1, canvas.height));
  cv::parallel_for_(cv::Range(0, bands), [&](const cv::Range& range) {
    for (int band = range.start; band < range.end; ++band) {
      const int top = canvas.height * band / bands, bottom = canvas.height * (band + 1) / bands - 1;
      for (const Face& face : drawn)
        for (int y = std::max(face.y0, top); y <= std::min(face.y1, bottom); ++y)
          for (int x = face.x0; x <= face.x1; ++x) {
            const Eigen::Vector2d l = face.inverse * (Eigen::Vector2d(x + 0.5, y + 0.5) - face.a);
            constexpr double kEps = -1e-9; // shared edges covered by both triangles: no cracks
            if (l.x() < kEps || l.y() < kEps || l.x() + l.y() > 1 - kEps) continue;
            const Eigen::Vector2d t = face.ta + l.x() * (face.tb - face.ta) + l.y() * (face.tc - face.ta);
            const cv::Vec4d s = sample(texture, t.x(), t.y());
            const double alpha = s[3] / 255;
            if (alpha <= 0) continue;
            cv::Vec4b& d = out.at<cv::Vec4b>(y, x);
            const double da = d[3] / 255.0, oa = alpha + da * (1 - alpha);
            for (int k = 0; k < 3; ++k)
              d[k] = cv::saturate_cast<uchar>((s[k] * alpha + d[k] * da * (1 - alpha)) / oa);
            d[3] = cv::saturate_cast<uchar>(255 * oa);
          }
    }
  });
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
  paint_from_rim(bgra, holes);
}

std::vector<bool> slit_faces(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX3i& F) {
  // Each boundary edge's outward normal, from its face's orientation: the outside is on its right for a
  // counter-clockwise face.
  std::vector<Eigen::Vector2d> normal(static_cast<size_t>(T.rows()), Eigen::Vector2d::Zero());
  for (const BoundaryEdge& e : boundary_edges(F)) {
    const Eigen::Vector2d e1 = T.row(F(e.face, 1)) - T.row(F(e.face, 0));
    const Eigen::Vector2d e2 = T.row(F(e.face, 2)) - T.row(F(e.face, 0));
    const double turn = e1.x() * e2.y() - e1.y() * e2.x() > 0 ? 1 : -1;
    const Eigen::Vector2d d = T.row(e.b) - T.row(e.a);
    const Eigen::Vector2d out = turn * Eigen::Vector2d(d.y(), -d.x());
    normal[static_cast<size_t>(e.a)] += out, normal[static_cast<size_t>(e.b)] += out;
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

std::vector<std::vector<int>> boundary_along(const cv::Mat& cuts, const Eigen::MatrixX2d& T,
                                            const Eigen::MatrixX3i& F) {
  if (cuts.empty() || cv::countNonZero(cuts) == 0) return {};
  // A boundary loop's next vertex after each of its vertices, as the faces run their edges.
  std::map<int, int> next;
  for (const BoundaryEdge& e : boundary_edges(F)) next[e.a] = e.b;
  // On a cut: within two and a half pixels of one at rest (the mesh's boundary runs along a cut's sides).
  cv::Mat near;
  cv::dilate(cuts, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  const auto on = [&](int v) {
    const int x = static_cast<int>(std::floor(T(v, 0))), y = static_cast<int>(std::floor(T(v, 1)));
    return x >= 0 && y >= 0 && x < near.cols && y < near.rows && near.at<uchar>(y, x) != 0;
  };
  std::vector<std::vector<int>> out;
  std::map<int, bool> seen;
  for (const auto& [first, unused] : next) {
    if (seen[first]) continue;
    std::vector<int> loop{first};
    seen[first] = true;
    for (int v = next[first]; v != first && next.count(v) && !seen[v]; v = next[v]) loop.push_back(v), seen[v] = true;
    // Runs of consecutive vertices on a cut, starting from a vertex off every cut.
    const auto start = std::find_if(loop.begin(), loop.end(), [&](int v) { return !on(v); });
    if (start == loop.end()) continue;
    std::rotate(loop.begin(), start, loop.end());
    std::vector<int> run;
    for (size_t k = 0; k <= loop.size(); ++k) {
      if (k < loop.size() && on(loop[k])) {
        run.push_back(loop[k]);
        continue;
      }
      if (run.size() >= 3) out.push_back(run);
      run.clear();
    }
  }
  return out;
}

cv::Mat render_slit(const cv::Mat& texture, const Eigen::MatrixX2d& T, const Eigen::MatrixX2d& V,
                    const Eigen::MatrixX3i& F, cv::Size canvas, double grow, double pinhole,
                    const std::vector<int>& order, const std::vector<bool>& given,
                    const std::vector<std::vector<int>>& gussets) {
  cv::Mat out = render_textured(texture, T, V, F, canvas, order);
  if (!gussets.empty()) {
    // Each stretch closed by the segment between its ends (the cut's mouth) is the gap the cut has opened:
    // painted where the frame leaves it transparent.
    constexpr int kShift = 4;
    cv::Mat gaps = cv::Mat::zeros(canvas, CV_8U);
    for (const auto& run : gussets) {
      std::vector<cv::Point> polygon;
      for (const int v : run)
        polygon.emplace_back(static_cast<int>(std::lround(V(v, 0) * (1 << kShift))),
                             static_cast<int>(std::lround(V(v, 1) * (1 << kShift))));
      cv::fillPoly(gaps, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_8, kShift);
    }
    std::vector<cv::Mat> channels;
    cv::split(out, channels);
    gaps &= channels[3] < 128;
    paint_from_rim(out, gaps);
  }
  if (grow > 0) {
    // The faces beside the slits cover a band along each side of every slit; closing that band (a disk of
    // radius `grow`) finds the cracks between its sides, which are painted from their rims. A slit opened
    // wider shows what is behind it, with the legs' edges as the mesh draws them (growing each face about
    // its centroid instead had their corners poke out past those edges as a sawtooth).
    const std::vector<bool> beside = given.empty() ? slit_faces(texture, T, F) : given;
    cv::Mat band = cv::Mat::zeros(canvas, CV_8U);
    constexpr int kShift = 4;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      if (!beside[static_cast<size_t>(f)]) continue;
      cv::Point tri[3];
      for (int k = 0; k < 3; ++k)
        tri[k] = cv::Point(static_cast<int>(std::lround(V(F(f, k), 0) * (1 << kShift))),
                           static_cast<int>(std::lround(V(F(f, k), 1) * (1 << kShift))));
      cv::fillConvexPoly(band, tri, 3, cv::Scalar(255), cv::LINE_8, kShift);
    }
    const cv::Rect box = cv::boundingRect(band);
    if (box.area() > 0) {
      const int r = static_cast<int>(std::ceil(grow));
      const cv::Rect roi = (box + cv::Size(4 * r, 4 * r) - cv::Point(2 * r, 2 * r)) & cv::Rect(cv::Point(0, 0), canvas);
      cv::Mat closed;
      cv::morphologyEx(band(roi), closed, cv::MORPH_CLOSE,
                       cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
      std::vector<cv::Mat> channels;
      cv::split(out, channels);
      cv::Mat cracks = cv::Mat::zeros(canvas, CV_8U);
      cracks(roi) = closed & (channels[3](roi) < 128);
      paint_from_rim(out, cracks);
    }
  }
  fill_small_holes(out, pinhole);
  return out;
}

} // namespace retarget2d
