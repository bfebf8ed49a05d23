#include "retarget2d/mesh/outline.h"

#include "retarget2d/error.h"
#include "retarget2d/image/foreground_mask.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace retarget2d {
namespace {

// The smallest simplification tolerance tried before the mask itself is opened, in pixels.
constexpr double kMinTolerance = 0.35;

double cross(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

int orient(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c) {
  const double o = cross(b - a, c - a);
  return (o > 0) - (o < 0);
}

bool on_segment(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_touch(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c,
                    const Eigen::RowVector2d& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0 && (o1 || o2 || o3 || o4)) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
         (o4 == 0 && on_segment(c, d, b));
}

// Marching squares on the pixel centres of `mask`, iso-level half-way: loops through the midpoints of the
// pixel edges between foreground and background, so a loop's area is the pixel count it encloses (to
// 1/8 pixel per corner) and never half a pixel short all round, as loops through the outermost pixel
// centres are. Diagonal neighbours count as joined (8-connected foreground), and the loops of a neck one
// pixel wide stay 0.7 pixels apart: the loops come out simple. Points are pixel-corner coordinates.
std::vector<std::vector<cv::Point2f>> marching_squares(const cv::Mat& mask) {
  cv::Mat m;
  cv::copyMakeBorder(mask != 0, m, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  const int rows = m.rows, cols = m.cols;
  // Crossing points: on the horizontal link from centre (r, c) to (r, c+1), id 2 * (r * cols + c), and on
  // the vertical link from (r, c) to (r+1, c), id 2 * (r * cols + c) + 1.
  auto h = [&](int r, int c) { return 2 * (r * cols + c); };
  auto v = [&](int r, int c) { return 2 * (r * cols + c) + 1; };
  std::unordered_map<int, std::array<int, 2>> next;
  auto link = [&](int p, int q) {
    for (int a : {p, q}) {
      auto it = next.try_emplace(a, std::array<int, 2>{-1, -1}).first;
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = a == p ? q : p;
    }
  };
  for (int r = 0; r + 1 < rows; ++r) {
    const uchar* top = m.ptr<uchar>(r);
    const uchar* bot = m.ptr<uchar>(r + 1);
    for (int c = 0; c + 1 < cols; ++c) {
      const bool a = top[c], b = top[c + 1], d = bot[c], e = bot[c + 1]; // a b / d e
      const int code = a << 3 | b << 2 | e << 1 | d;
      if (code == 0 || code == 15) continue;
      const int T = h(r, c), B = h(r + 1, c), L = v(r, c), R = v(r, c + 1);
      switch (code) {
      case 0b1010:
        link(L, T), link(R, B);
        break; // a and e joined across the cell: cut off b and d
      case 0b0101:
        link(T, R), link(B, L);
        break; // b and d joined: cut off a and e
      default: {
        int ends[2], n = 0;
        if (a != b) ends[n++] = T;
        if (b != e) ends[n++] = R;
        if (d != e) ends[n++] = B;
        if (a != d) ends[n++] = L;
        link(ends[0], ends[1]);
      }
      }
    }
  }
  auto point = [&](int id) {
    const int cell = id / 2, r = cell / cols, c = cell % cols;
    // Centre (r, c) of the padded mask is pixel (r-1, c-1), at (c - 0.5, r - 0.5) in corner coordinates.
    return id % 2 == 0 ? cv::Point2f(c, r - 0.5f) : cv::Point2f(c - 0.5f, r);
  };
  std::vector<std::vector<cv::Point2f>> loops;
  std::unordered_set<int> seen;
  for (const auto& [start, unused] : next) {
    if (seen.count(start)) continue;
    std::vector<cv::Point2f> loop;
    for (int prev = -1, at = start; !seen.count(at);) {
      seen.insert(at);
      loop.push_back(point(at));
      const auto& n = next.at(at);
      const int to = n[0] != prev ? n[0] : n[1];
      prev = at, at = to;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

Eigen::MatrixX2d to_matrix(const std::vector<cv::Point2f>& pts) {
  Eigen::MatrixX2d P(pts.size(), 2);
  for (size_t i = 0; i < pts.size(); ++i) P.row(i) << pts[i].x, pts[i].y;
  return P;
}

// One attempt: trace and simplify; empty when the simplified loops are not simple.
std::vector<Eigen::MatrixX2d> trace(const cv::Mat& mask, double tolerance) {
  std::vector<Eigen::MatrixX2d> loops;
  for (auto& dense : marching_squares(mask)) {
    std::vector<cv::Point2f> simplified;
    if (tolerance > 0)
      cv::approxPolyDP(dense, simplified, tolerance, true);
    else
      simplified = std::move(dense);
    if (simplified.size() < 3) continue;
    Eigen::MatrixX2d P = to_matrix(simplified);
    if (std::abs(signed_area(P)) >= 1.0) loops.push_back(std::move(P)); // else a sliver with no pixel inside
  }
  if (loops.empty()) return {};
  // One component: every hole lies inside the outer loop, which therefore has the largest area.
  auto outer = std::max_element(loops.begin(), loops.end(), [](const auto& p, const auto& q) {
    return std::abs(signed_area(p)) < std::abs(signed_area(q));
  });
  std::iter_swap(loops.begin(), outer);
  for (size_t i = 0; i < loops.size(); ++i)
    if ((signed_area(loops[i]) > 0) != (i == 0)) loops[i] = loops[i].colwise().reverse().eval();
  if (!loops_are_simple(loops)) return {};
  return loops;
}

} // namespace

double signed_area(const Eigen::MatrixX2d& P) {
  double a = 0;
  for (Eigen::Index i = 0, n = P.rows(); i < n; ++i) a += cross(P.row(i), P.row((i + 1) % n));
  return 0.5 * a;
}

bool loops_are_simple(const std::vector<Eigen::MatrixX2d>& loops) {
  struct Segment {
    Eigen::RowVector2d a, b;
    int loop, index, size;
    double xmin, xmax;
  };
  std::vector<Segment> segs;
  for (int l = 0; l < static_cast<int>(loops.size()); ++l) {
    const Eigen::MatrixX2d& P = loops[l];
    const int n = static_cast<int>(P.rows());
    for (int i = 0; i < n; ++i) {
      Segment s{P.row(i), P.row((i + 1) % n), l, i, n, 0, 0};
      s.xmin = std::min(s.a.x(), s.b.x());
      s.xmax = std::max(s.a.x(), s.b.x());
      segs.push_back(s);
    }
  }
  std::sort(segs.begin(), segs.end(), [](const Segment& s, const Segment& t) { return s.xmin < t.xmin; });
  for (size_t i = 0; i < segs.size(); ++i) {
    const Segment& s = segs[i];
    for (size_t j = i + 1; j < segs.size() && segs[j].xmin <= s.xmax; ++j) {
      const Segment& t = segs[j];
      if (s.loop == t.loop && (t.index == (s.index + 1) % s.size || s.index == (t.index + 1) % s.size)) {
        // Consecutive edges p-c, c-q share the corner c; they may not fold back along each other.
        const Segment& first = t.index == (s.index + 1) % s.size ? s : t;
        const Segment& second = &first == &s ? t : s;
        if (orient(first.a, first.b, second.b) == 0 && (first.a - first.b).dot(second.b - first.b) > 0) return false;
        continue;
      }
      if (std::max(std::min(s.a.y(), s.b.y()), std::min(t.a.y(), t.b.y())) >
          std::min(std::max(s.a.y(), s.b.y()), std::max(t.a.y(), t.b.y())))
        continue;
      if (segments_touch(s.a, s.b, t.a, t.b)) return false;
    }
  }
  return true;
}

Outline outline_from_mask(const cv::Mat& mask, double tolerance) {
  cv::Mat m = mask;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (tolerance <= 0) { // marching squares' loops are simple as they are
      Outline out{trace(m, 0)};
      if (!out.loops.empty()) return out;
    }
    for (double tol = std::max(tolerance, kMinTolerance);; tol = std::max(kMinTolerance, 0.5 * tol)) {
      Outline out{trace(m, tol)};
      if (!out.loops.empty()) return out;
      if (tol <= kMinTolerance) break;
    }
    // Spurs and pinches one pixel wide: a 3x3 opening removes them and nothing wider.
    cv::morphologyEx(mask, m, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    m = largest_component(m);
  }
  throw InputError("the outline touches itself and cannot be made a simple polygon");
}

} // namespace retarget2d
