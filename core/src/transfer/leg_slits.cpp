#include "retarget2d/transfer/leg_slits.h"

#include "retarget2d/matching/skeleton_graph.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace retarget2d {

namespace {

// The slit moved off the stroke it follows onto the far leg's side, so the near leg, whose outline the
// stroke is, keeps all of it once the legs part (cut through the stroke's middle, both legs showed half a
// stroke). The near leg is the side of the cut with more of the corridor (the stem's width around it): it
// covers the far one there.
// At each point the stroke's far edge is the first light pixel along the normal; the slit's near edge goes
// there. Nothing moves on a flat silhouette (no stroke) or where no far edge lies within a third of the
// leg's half-thickness r.
std::vector<cv::Point> beside_stroke(const std::vector<cv::Point>& path, const cv::Mat& corridor, const cv::Mat& grey,
                                     double lo, double hi, double r, int width) {
  if (hi - lo < 48 || path.size() < 3) return path;
  const auto pixel = [](const cv::Point2d& q) {
    return cv::Point(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  };
  const auto value = [&](const cv::Mat& m, const cv::Point2d& q) { // -1 off the picture
    const cv::Point c = pixel(q);
    return c.x >= 0 && c.y >= 0 && c.x < m.cols && c.y < m.rows ? static_cast<int>(m.at<uchar>(c)) : -1;
  };
  const int reach = std::max(2, static_cast<int>(std::lround(r / 3)));
  std::vector<cv::Point2d> normal(path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const cv::Point2d d = cv::Point2d(path[std::min(i + 2, path.size() - 1)] - path[i >= 2 ? i - 2 : 0]);
    const double len = std::hypot(d.x, d.y);
    normal[i] = len > 0 ? cv::Point2d(-d.y / len, d.x / len) : cv::Point2d(0, 0);
  }
  // Which way the normal points to the far side: the way the corridor ends sooner.
  double vote = 0;
  for (size_t i = 0; i < path.size(); ++i)
    for (const int sign : {1, -1})
      for (int t = 1; t <= 2 * r && value(corridor, cv::Point2d(path[i]) + sign * t * normal[i]) > 0; ++t) vote -= sign;
  if (vote == 0) return path;
  const double far = vote > 0 ? 1 : -1;
  std::vector<double> offset(path.size(), -1);
  for (size_t i = 0; i < path.size(); ++i)
    for (int t = 1; t <= reach && offset[i] < 0; ++t)
      if (value(grey, cv::Point2d(path[i]) + far * t * normal[i]) > lo + 0.5 * (hi - lo)) offset[i] = t;
  std::vector<cv::Point> out = path;
  for (size_t i = 1; i < path.size(); ++i) { // the notch end stays
    if (offset[i] < 0) continue;
    const cv::Point2d q = cv::Point2d(path[i]) + far * (offset[i] + 0.5 * width) * normal[i];
    if (value(corridor, q) > 0) out[i] = pixel(q);
  }
  return out;
}

// The cheapest 8-connected way through a stroke of even darkness zigzags from pixel to pixel, and a mesh
// cut along a zigzag shows it as a sawtooth once the legs part: smoothed over a quarter of the leg's
// half-thickness r (ends kept), the cut runs along the stroke as a pen would.
std::vector<cv::Point> smoothed(const std::vector<cv::Point>& path, double r) {
  const int half = std::max(1, static_cast<int>(std::lround(0.25 * r)));
  std::vector<cv::Point> out;
  for (int i = 0; i < static_cast<int>(path.size()); ++i) {
    const int w = std::min({half, i, static_cast<int>(path.size()) - 1 - i});
    cv::Point2d sum(0, 0);
    for (int k = i - w; k <= i + w; ++k) sum += cv::Point2d(path[static_cast<size_t>(k)]);
    out.emplace_back(static_cast<int>(std::lround(sum.x / (2 * w + 1))),
                     static_cast<int>(std::lround(sum.y / (2 * w + 1))));
  }
  return out;
}

// The slit's way from the notch to its end through a drawing: where the near leg is drawn over the far
// one, its outline stroke separates them, so the cut follows the darkest way (the least-cost path, darkness
// relative to the corridor's own range) within a corridor of one leg thickness around the stem. On a flat
// silhouette every way costs the same per pixel and the path is the stem's straightest.
std::vector<cv::Point> along_strokes(const cv::Mat& mask, const cv::Mat& picture, const std::vector<cv::Point>& stem,
                                     double r, int width) {
  cv::Mat corridor = cv::Mat::zeros(mask.size(), CV_8U);
  cv::polylines(corridor, stem, false, cv::Scalar(255), std::max(3, static_cast<int>(std::lround(2 * r))), cv::LINE_8);
  cv::Mat inner;
  cv::erode(mask, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  corridor &= inner;
  cv::Mat grey;
  cv::cvtColor(picture, grey, cv::COLOR_BGRA2GRAY);
  double lo = 255, hi = 0;
  cv::minMaxLoc(grey, &lo, &hi, nullptr, nullptr, corridor);
  // The path starts at the first corridor pixel up from the notch and ends at the stem's end.
  cv::Point start(-1, -1);
  for (size_t k = 1; k < stem.size() && start.x < 0; ++k) {
    const cv::Point a = stem[k - 1], b = stem[k];
    const int steps = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) + 1;
    for (int i = 0; i <= steps && start.x < 0; ++i) {
      const cv::Point q(a.x + (b.x - a.x) * i / steps, a.y + (b.y - a.y) * i / steps);
      if (q.x >= 0 && q.y >= 0 && q.x < mask.cols && q.y < mask.rows && corridor.at<uchar>(q)) start = q;
    }
  }
  const cv::Point goal = stem.back();
  if (start.x < 0 || goal.x < 0 || goal.y < 0 || goal.x >= mask.cols || goal.y >= mask.rows ||
      !corridor.at<uchar>(goal))
    return stem;
  const double range = std::max(hi - lo, 1.0);
  const auto cost = [&](const cv::Point& q) {
    const double light = (grey.at<uchar>(q) - lo) / range; // 0 on the darkest pixel of the corridor
    return 0.05 + light * light;
  };
  cv::Mat dist(mask.size(), CV_64F, cv::Scalar(std::numeric_limits<double>::infinity()));
  cv::Mat from(mask.size(), CV_32S, cv::Scalar(-1));
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const auto key = [&](const cv::Point& q) { return q.y * mask.cols + q.x; };
  dist.at<double>(start) = 0;
  queue.emplace(0, key(start));
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    const cv::Point q(k % mask.cols, k / mask.cols);
    if (d > dist.at<double>(q)) continue;
    if (q == goal) break;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point n(q.x + dx, q.y + dy);
        if ((dx == 0 && dy == 0) || n.x < 0 || n.y < 0 || n.x >= mask.cols || n.y >= mask.rows ||
            !corridor.at<uchar>(n))
          continue;
        const double nd = d + cost(n) * std::hypot(dx, dy);
        if (nd < dist.at<double>(n)) {
          dist.at<double>(n) = nd, from.at<int>(n) = k;
          queue.emplace(nd, key(n));
        }
      }
  }
  if (from.at<int>(goal) < 0) return stem;
  std::vector<cv::Point> path{goal};
  while (path.back() != start) {
    const int k = from.at<int>(path.back());
    path.emplace_back(k % mask.cols, k / mask.cols);
  }
  std::reverse(path.begin(), path.end());
  std::vector<cv::Point> smooth{stem.front()}; // out through the notch
  const std::vector<cv::Point> along = smoothed(path, r);
  smooth.insert(smooth.end(), along.begin(), along.end());
  return beside_stroke(smooth, corridor, grey, lo, hi, r, width);
}

// The strokes a drawing has inside its silhouette, off its outline: dark pixels (nearer the character's
// darkest, its 2nd percentile, than its median) deeper than the outline's own stroke (as deep as most of
// the character's pixels that deep are dark). Empty on a flat silhouette or a drawing without outline.
struct InnerStrokes {
  cv::Mat mask;  // CV_8U, nonzero on them
  cv::Mat depth; // CV_32F, each pixel's distance to the background
  int outline = 0;
};
InnerStrokes inner_strokes(const cv::Mat& mask, const cv::Mat& picture) {
  InnerStrokes out;
  cv::Mat grey;
  cv::cvtColor(picture, grey, cv::COLOR_BGRA2GRAY);
  cv::distanceTransform(mask, out.depth, cv::DIST_L2, 3);
  int histogram[256] = {0}, count = 0;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<uchar>(y, x)) ++histogram[grey.at<uchar>(y, x)], ++count;
  int lo = -1, median = -1;
  for (int v = 0, below = 0; v < 256; ++v) {
    below += histogram[v];
    if (lo < 0 && 50 * below >= count) lo = v;
    if (median < 0 && 2 * below >= count) median = v;
  }
  if (count == 0 || median - lo < 24) return out;
  const cv::Mat dark = mask & (grey <= lo + 0.4 * (median - lo));
  constexpr int kDeepest = 32;
  int all[kDeepest] = {0}, in_stroke[kDeepest] = {0};
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      const long d = std::lround(out.depth.at<float>(y, x));
      if (d > 0 && d < kDeepest) ++all[d], in_stroke[d] += dark.at<uchar>(y, x) != 0;
    }
  for (int d = 1; d < kDeepest && all[d] > 0 && 2 * in_stroke[d] >= all[d]; ++d) out.outline = d;
  if (out.outline > 0) out.mask = dark & (out.depth > out.outline + 1);
  return out;
}

// Where a near leg is drawn over the body (a thigh, an upper arm), its outline stroke runs on into the
// silhouette from the corner where it meets the body's outline. The cut-out puppet is cut free along it,
// so the leg swings over the body rather than dragging its flank along (leg_cuts makes the project's own
// motions so). Each side of every bone from the trunk to a leg is tried: a line 1.3 of the leg's
// half-thicknesses r out from the leg's way up (the bone's lower half), followed down from the trunk
// node's height, leaves the silhouette at the corner. From there the cut follows the drawing's inner
// strokes (dark pixels deeper than the outline's own stroke, from where one meets the outline within r of
// the corner) up to the highest one reached below a quarter of the way through the body above the corner,
// and is kept where it climbed at least half that far. A far leg's side (drawn under the body, whose
// outline runs on across it), a flat silhouette and a drawing without outline strokes have none; a side
// with a slit (between two legs) keeps the slit. Cut half the way up, as the generator does, the horse
// gallop onto itself was 1.04 % off (0.97 % as kept), the horse onto the goat 1.52 % (1.44 %).
void flank_cuts(const cv::Mat& mask, const Skeleton& s, const SkeletonGraph& g, const BodyPlan& plan,
                const std::vector<bool>& trunk, const cv::Mat& picture, cv::Mat& cuts, cv::Mat& flanks) {
  const InnerStrokes strokes = inner_strokes(mask, picture);
  if (strokes.mask.empty()) return;
  const cv::Mat& inner = strokes.mask;
  const cv::Mat& depth = strokes.depth;
  const int stroke = strokes.outline;
  const auto pixel = [](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  };
  const auto in = [](const cv::Mat& m, const cv::Point& q) {
    return q.x >= 0 && q.y >= 0 && q.x < m.cols && q.y < m.rows && m.at<uchar>(q) != 0;
  };
  const auto key = [&](const cv::Point& q) { return q.y * mask.cols + q.x; };
  for (size_t t = 0; t < s.nodes.size(); ++t) {
    if (!trunk[t]) continue;
    const Eigen::Vector2d top(s.nodes[t].x, s.nodes[t].y);
    for (const auto& link : g.next[t]) {
      const Role role = plan.role[static_cast<size_t>(link.to)];
      if (role != Role::FrontLeg && role != Role::HindLeg) continue;
      const Skeleton::Bone& bone = s.bones[static_cast<size_t>(link.bone)];
      const Eigen::Index n = bone.path.rows();
      if (n < 6) continue;
      const bool forward = g.index.at(bone.from) == static_cast<int>(t);
      const auto row = [&](Eigen::Index i) { return forward ? i : n - 1 - i; }; // from the trunk down
      std::vector<double> lower;
      for (Eigen::Index i = n / 2; i < n; ++i) lower.push_back(bone.radius(row(i)));
      std::nth_element(lower.begin(), lower.begin() + static_cast<long>(lower.size() / 2), lower.end());
      const double r = std::max(lower[lower.size() / 2], 1.0);
      const Eigen::Vector2d low = bone.path.row(row(n / 2)).transpose();
      const Eigen::Vector2d end = bone.path.row(row(n - 1)).transpose();
      if ((low - end).norm() < 1e-9) continue;
      const Eigen::Vector2d up = (low - end).normalized(), across(-up.y(), up.x());
      const double height = (top - low).dot(up), depth_below = (low - end).norm();
      const auto rise = [&](const cv::Point& q) { return (Eigen::Vector2d(q.x, q.y) - top).dot(up); };
      for (const double sign : {1.0, -1.0}) {
        double l = height;
        cv::Point corner;
        for (; l > -depth_below; l -= 1)
          if (!in(mask, corner = pixel(low + l * up + sign * 1.3 * r * across))) break;
        if (l == height || l <= -depth_below) continue; // outside from the start, or never out
        const int w = static_cast<int>(std::ceil(r));
        bool slit = false;
        for (int dy = -w; dy <= w && !slit; ++dy)
          for (int dx = -w; dx <= w && !slit; ++dx)
            slit = dx * dx + dy * dy <= w * w && in(cuts, corner + cv::Point(dx, dy));
        if (slit) continue;
        double body = 4; // the body's depth above the corner, along the leg's way up
        while (in(mask, pixel(Eigen::Vector2d(corner.x, corner.y) + body * up))) body += 1;
        const double cap = rise(corner) + 0.25 * body;
        // Breadth first: the fewest steps along the strokes from the outline to each pixel, within half the
        // body's depth of the corner (twice the climb), so a stroke running on across the body (a belly's
        // fur, a far leg's top) is not followed to another leg.
        cv::Mat from(mask.size(), CV_32S, cv::Scalar(-1));
        std::queue<cv::Point> queue;
        for (int dy = -w; dy <= w; ++dy)
          for (int dx = -w; dx <= w; ++dx) {
            const cv::Point q = corner + cv::Point(dx, dy);
            if (dx * dx + dy * dy <= w * w && in(inner, q) && depth.at<float>(q) <= stroke + 3 && rise(q) <= cap)
              from.at<int>(q) = key(q), queue.push(q);
          }
        cv::Point highest(-1, -1);
        while (!queue.empty()) {
          const cv::Point q = queue.front();
          queue.pop();
          if (highest.x < 0 || rise(q) > rise(highest)) highest = q;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const cv::Point m(q.x + dx, q.y + dy);
              if (in(inner, m) && from.at<int>(m) < 0 && rise(m) <= cap && cv::norm(m - corner) <= 0.5 * body)
                from.at<int>(m) = key(q), queue.push(m);
            }
        }
        if (highest.x < 0 || rise(highest) - rise(corner) < 0.5 * (cap - rise(corner))) continue;
        std::vector<cv::Point> path{highest};
        for (int k = from.at<int>(highest); k != key(path.back()); k = from.at<int>(path.back()))
          path.emplace_back(k % mask.cols, k / mask.cols);
        // Out through the outline, the shortest way from where the stroke meets it: the cut opens onto the
        // background there (closed there, the outline's stroke held the leg to the belly as a hinge and
        // kept little of what the cut is for: the panther's gallop onto itself 0.94 -> 1.06 %, measured
        // before the cut was smoothed).
        const cv::Point foot = path.back();
        cv::Point out(-1, -1);
        const int o = stroke + 4;
        for (int dy = -o; dy <= o; ++dy)
          for (int dx = -o; dx <= o; ++dx) {
            const cv::Point q = foot + cv::Point(dx, dy);
            if (!in(mask, q) && (out.x < 0 || cv::norm(q - foot) < cv::norm(out - foot))) out = q;
          }
        if (out.x < 0) continue;
        std::reverse(path.begin(), path.end());
        std::vector<cv::Point> line{out};
        const std::vector<cv::Point> along = smoothed(path, r);
        line.insert(line.end(), along.begin(), along.end());
        const int width = std::clamp(static_cast<int>(std::lround(0.08 * r)), 2, 6);
        cv::polylines(cuts, line, false, cv::Scalar(255), width, cv::LINE_8);
        cv::polylines(flanks, line, false, cv::Scalar(255), width, cv::LINE_8);
      }
    }
  }
}

} // namespace

LegSlits leg_slits(const cv::Mat& mask, const Skeleton& s, const BodyPlan& plan, const cv::Mat& picture,
                   bool flanks) {
  LegSlits out;
  out.mask = cv::Mat::zeros(mask.size(), CV_8U);
  out.flanks = cv::Mat::zeros(mask.size(), CV_8U);
  if (plan.trunk.empty()) return out;
  const SkeletonGraph g(s);
  const auto at = [&](int i) {
    return Eigen::Vector2d(s.nodes[static_cast<size_t>(i)].x, s.nodes[static_cast<size_t>(i)].y);
  };
  std::vector<bool> trunk(s.nodes.size(), false);
  for (const int n : plan.trunk) trunk[static_cast<size_t>(n)] = true;
  const auto inside = [&](const Eigen::Vector2d& p) {
    const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
    return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) != 0;
  };
  // Every leg end (toes and heels too: a foot may be one end or two), by leg role.
  std::vector<int> ends[2];
  for (size_t i = 0; i < s.nodes.size(); ++i)
    if (g.next[i].size() == 1 && (plan.role[i] == Role::FrontLeg || plan.role[i] == Role::HindLeg))
      ends[plan.role[i] == Role::FrontLeg ? 0 : 1].push_back(static_cast<int>(i));
  std::vector<std::pair<int, int>> pairs;
  for (const auto& group : ends)
    for (size_t i = 0; i < group.size(); ++i)
      for (size_t j = i + 1; j < group.size(); ++j) pairs.emplace_back(group[i], group[j]);
  std::set<int> cut; // nodes where legs part, each cut once
  for (const auto& [ea, eb] : pairs) {
    const std::vector<int> a = g.path_to(ea, trunk), b = g.path_to(eb, trunk);
    if (a.back() != b.back() || !trunk[static_cast<size_t>(a.back())]) continue;
    // Walk down from the trunk while both legs share the path: the last shared node is where they part.
    size_t shared = 0;
    while (shared + 1 < std::min(a.size(), b.size()) && a[a.size() - 2 - shared] == b[b.size() - 2 - shared]) ++shared;
    if (shared == 0) continue; // they part at the trunk: nothing glued
    const int part = a[a.size() - 1 - shared], top = a.back();
    // The stem, from where the legs part up to the trunk, along its bones' paths.
    std::vector<Eigen::Vector2d> stem;
    for (size_t k = a.size() - 1 - shared; k + 1 < a.size(); ++k)
      for (const auto& link : g.next[static_cast<size_t>(a[k])]) {
        if (link.to != a[k + 1]) continue;
        const Skeleton::Bone& bone = s.bones[static_cast<size_t>(link.bone)];
        const bool forward = g.index.at(bone.from) == a[k];
        for (Eigen::Index i = 0; i < bone.path.rows(); ++i)
          stem.push_back(bone.path.row(forward ? i : bone.path.rows() - 1 - i).transpose());
        break;
      }
    const double r_top = std::max(s.nodes[static_cast<size_t>(top)].radius, 1.0);
    const double r_part = std::max(s.nodes[static_cast<size_t>(part)].radius, 1.0);
    // Two legs, not a toe and a heel: each reaches at least three thicknesses below where they part.
    if ((at(ea) - at(part)).norm() < 3 * r_part || (at(eb) - at(part)).norm() < 3 * r_part || !cut.insert(part).second)
      continue;
    // The notch: down the bisector of the two legs from where they part, to the background.
    const Eigen::Vector2d p = at(part);
    const Eigen::Vector2d da = (at(a[a.size() - 2 - shared]) - p).normalized(),
                          db = (at(b[b.size() - 2 - shared]) - p).normalized();
    Eigen::Vector2d down = da + db;
    if (down.norm() < 1e-9) continue;
    down.normalize();
    // Legs may touch all the way down: search as far as the shorter leg reaches.
    double reach = 0;
    for (const auto* leg : {&a, &b}) {
      const double d = (at(leg->front()) - p).norm() + 2 * r_part;
      reach = reach == 0 ? d : std::min(reach, d);
    }
    Eigen::Vector2d notch = p;
    for (double t = 0; t < reach && inside(notch); t += 0.5) notch = p + t * down;
    if (inside(notch)) continue; // no background between them: not two legs side by side
    std::vector<cv::Point> line{cv::Point(static_cast<int>(std::lround(notch.x() + down.x())),
                                          static_cast<int>(std::lround(notch.y() + down.y())))};
    for (const Eigen::Vector2d& q : stem) {
      if ((q - at(top)).norm() < r_top) break;
      line.emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
    }
    if (line.size() < 2) continue;
    const int width = std::clamp(static_cast<int>(std::lround(0.08 * r_part)), 2, 6);
    if (!picture.empty()) line = along_strokes(mask, picture, line, r_part, width);
    cv::polylines(out.mask, line, false, cv::Scalar(255), width, cv::LINE_8);
    const auto id = [&](int i) { return s.nodes[static_cast<size_t>(i)].id; };
    out.stems.push_back({id(top), id(part), id(a[a.size() - 2 - shared]), id(b[b.size() - 2 - shared])});
  }
  if (flanks && !picture.empty()) flank_cuts(mask, s, g, plan, trunk, picture, out.mask, out.flanks);
  return out;
}

Skeleton split_stems(const Skeleton& skeleton, const std::vector<LegStem>& stems) {
  Skeleton out = skeleton;
  int next_id = 0;
  for (const auto& n : out.nodes) next_id = std::max(next_id, n.id + 1);
  int next_bone = 0;
  for (const auto& b : out.bones) next_bone = std::max(next_bone, b.id + 1);
  for (const LegStem& stem : stems) {
    const SkeletonGraph g(out);
    if (!g.index.count(stem.top) || !g.index.count(stem.part) || !g.index.count(stem.leg_a) ||
        !g.index.count(stem.leg_b))
      continue;
    std::vector<bool> goal(out.nodes.size(), false);
    goal[static_cast<size_t>(g.index.at(stem.top))] = true;
    const std::vector<int> chain = g.path_to(g.index.at(stem.part), goal); // part ... top
    if (chain.size() < 2 || chain.back() != g.index.at(stem.top)) continue;
    const auto pos = [&](int id) {
      const Skeleton::Node& n = node(out, id);
      return Eigen::Vector2d(n.x, n.y);
    };
    // Which side leg b lies on, across the stem where the legs part.
    const Eigen::Vector2d up = (pos(out.nodes[static_cast<size_t>(chain[1])].id) - pos(stem.part)).normalized();
    Eigen::Vector2d side(-up.y(), up.x());
    if (side.dot(pos(stem.leg_b) - pos(stem.leg_a)) < 0) side = -side;
    const double r = std::max(node(out, stem.part).radius, 1.0);
    // Arc length from the top along the chain, for the offsets.
    std::vector<double> from_top(chain.size(), 0);
    for (size_t k = chain.size() - 1; k-- > 0;)
      from_top[k] = from_top[k + 1] + (pos(out.nodes[static_cast<size_t>(chain[k])].id) -
                                       pos(out.nodes[static_cast<size_t>(chain[k + 1])].id))
                                          .norm();
    const double total = std::max(from_top[0], 1e-9);
    const auto shift = [&](const Eigen::Vector2d& q, double sign) {
      // By the point's own distance from the top, measured straight: paths are close to their chords.
      const double w = std::clamp((q - pos(stem.top)).norm() / total, 0.0, 1.0);
      return Eigen::Vector2d(q + sign * 0.5 * r * w * side);
    };
    std::map<int, int> copy; // original node id -> its copy for leg b
    for (size_t k = 0; k + 1 < chain.size(); ++k) {
      Skeleton::Node n = out.nodes[static_cast<size_t>(chain[k])];
      const Eigen::Vector2d q = pos(n.id);
      n.id = next_id++;
      copy[out.nodes[static_cast<size_t>(chain[k])].id] = n.id;
      n.x = shift(q, 1).x(), n.y = shift(q, 1).y();
      out.nodes.push_back(n);
    }
    copy[stem.top] = stem.top;
    for (size_t k = 0; k + 1 < chain.size(); ++k) {
      Skeleton::Node& n = out.nodes[static_cast<size_t>(chain[k])];
      const Eigen::Vector2d q = shift(Eigen::Vector2d(n.x, n.y), -1);
      n.x = q.x(), n.y = q.y();
    }
    const size_t bones = out.bones.size();
    for (size_t i = 0; i < bones; ++i) {
      Skeleton::Bone& b = out.bones[i];
      const bool on_stem = copy.count(b.from) && copy.count(b.to);
      if (on_stem) {
        Skeleton::Bone c = b;
        c.id = next_bone++;
        c.from = copy[b.from], c.to = copy[b.to];
        for (Eigen::Index j = 0; j < b.path.rows(); ++j) {
          c.path.row(j) = shift(b.path.row(j).transpose(), 1).transpose();
          b.path.row(j) = shift(b.path.row(j).transpose(), -1).transpose();
        }
        out.bones.push_back(c);
      } else if ((b.from == stem.part && b.to == stem.leg_b) || (b.to == stem.part && b.from == stem.leg_b)) {
        (b.from == stem.part ? b.from : b.to) = copy[stem.part];
      }
    }
  }
  label_by_degree(out);
  return out;
}

} // namespace retarget2d
