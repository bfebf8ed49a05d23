#include "retarget2d/synth/character.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace retarget2d {
namespace {

using Layer = Anatomy::Layer;
using Tone = Anatomy::Tone;

// Drawing happens at this many times the output size, then is averaged down: anti-aliased edges.
constexpr int kSupersample = 4;
constexpr double kOutline = kOutlineWidth;

// A tapered capsule: circles at both ends joined by the quadrilateral of their outer tangents.
void capsule(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, double ra, double rb, const cv::Scalar& c) {
  constexpr int kShift = 3;
  auto P = [](const cv::Point2d& q) {
    return cv::Point(static_cast<int>(std::lround(q.x * (1 << kShift))),
                     static_cast<int>(std::lround(q.y * (1 << kShift))));
  };
  cv::circle(img, P(a), static_cast<int>(std::lround(ra * (1 << kShift))), c, cv::FILLED, cv::LINE_8, kShift);
  cv::circle(img, P(b), static_cast<int>(std::lround(rb * (1 << kShift))), c, cv::FILLED, cv::LINE_8, kShift);
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len <= std::abs(ra - rb)) return;
  const cv::Point2d u = d / len, n(-u.y, u.x);
  const double s = (ra - rb) / len, c2 = std::sqrt(1 - s * s); // tangent points lean towards the larger end
  const cv::Point2d na = n * c2 + u * s;
  const cv::Point2d nb(-n.x * c2 + u.x * s, -n.y * c2 + u.y * s);
  const std::vector<cv::Point> quad{P(a + na * ra), P(b + na * rb), P(b + nb * rb), P(a + nb * ra)};
  cv::fillConvexPoly(img, quad, c, cv::LINE_8, kShift);
}

} // namespace

DrawnCharacter draw_character(const Anatomy& a, int width) {
  const SegmentEnds ends = segment_ends(a);
  const size_t n = a.segments.size();
  // Bounding box of every capsule with its outline, in body lengths.
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (size_t i = 0; i < n; ++i)
    for (const auto& [q, r] : {std::pair{ends.start[i], a.segments[i].r0}, std::pair{ends.end[i], a.segments[i].r1}}) {
      lo = lo.cwiseMin(q - Eigen::Vector2d::Constant(r + kOutline));
      hi = hi.cwiseMax(q + Eigen::Vector2d::Constant(r + kOutline));
    }
  const double margin = 0.04 * (hi.x() - lo.x());
  DrawnCharacter out;
  out.origin = lo - Eigen::Vector2d::Constant(margin);
  out.scale = width / (hi.x() - lo.x() + 2 * margin);
  const int height = static_cast<int>(std::ceil((hi.y() - lo.y() + 2 * margin) * out.scale));

  const int S = kSupersample;
  const double k = out.scale * S; // body lengths to supersampled pixels
  auto at = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d p = out.pixel(q) * S;
    return cv::Point2d(p.x(), p.y());
  };
  cv::Mat colour(height * S, width * S, CV_8UC3, a.dark), alpha(height * S, width * S, CV_8U, cv::Scalar(0));
  auto tone = [&](Tone t) {
    switch (t) {
    case Tone::Coat:
      return a.coat;
    case Tone::Shade:
      return a.shade;
    case Tone::Dark:
      return a.dark;
    case Tone::Mane:
      return a.mane;
    case Tone::Light:
      return a.light;
    }
    return a.coat;
  };
  // Each layer: all its outlines first, then all its fills, so the parts of one layer merge into one shape.
  for (const Layer layer : {Layer::Far, Layer::Body, Layer::Near}) {
    for (int pass = 0; pass < 2; ++pass)
      for (size_t i = 0; i < n; ++i) {
        const auto& s = a.segments[i];
        if (s.layer != layer) continue;
        const cv::Point2d p = at(ends.start[i]), q = at(ends.end[i]);
        const double grow = pass == 0 ? kOutline * k : 0;
        capsule(colour, p, q, s.r0 * k + grow, s.r1 * k + grow, pass == 0 ? a.dark : tone(s.tone));
        if (pass == 0) capsule(alpha, p, q, s.r0 * k + grow, s.r1 * k + grow, 255);
        if (pass == 1 && !a.paws && is_foot(s.name)) { // the hoof: the last stretch of the leg, dark
          const cv::Point2d d = p - q;
          const cv::Point2d top = q + d * (0.07 * k / std::max(1e-9, std::hypot(d.x, d.y)));
          capsule(colour, top, q, s.r1 * k, s.r1 * 1.1 * k, a.dark);
        }
      }
  }
  // An eye (light with a pupil on a dark coat, a dark dot otherwise), and light from above: a soft
  // vertical gradient over the whole character.
  const auto joints = joint_positions(a);
  const Eigen::Vector2d poll = joints.at("poll"), nose = joints.at("nose");
  const Eigen::Vector2d dir = (nose - poll).normalized();
  const cv::Point2d eye = at(poll + 0.3 * (nose - poll) + 0.025 * Eigen::Vector2d(dir.y(), -dir.x()));
  const bool dark_coat = a.coat[0] + a.coat[1] + a.coat[2] < 240;
  const double eye_r = 0.022 * k;
  if (dark_coat) cv::circle(colour, eye, static_cast<int>(1.6 * eye_r), a.light, cv::FILLED, cv::LINE_AA);
  cv::circle(colour, eye, static_cast<int>(eye_r), cv::Scalar(20, 20, 20), cv::FILLED, cv::LINE_AA);
  for (int r = 0; r < colour.rows; ++r) {
    const double f = 1.12 - 0.3 * r / colour.rows;
    cv::Mat row = colour.row(r);
    row.convertTo(row, -1, f);
  }
  cv::Mat small_colour, small_alpha;
  cv::resize(colour, small_colour, {width, height}, 0, 0, cv::INTER_AREA);
  cv::resize(alpha, small_alpha, {width, height}, 0, 0, cv::INTER_AREA);
  cv::Mat channels[4];
  cv::split(small_colour, channels);
  channels[3] = small_alpha;
  cv::merge(channels, 4, out.image);

  // Ground truth: joints, skeleton, landmarks, all in output pixels.
  for (const auto& [name, q] : joints) out.joints[name] = out.pixel(q);
  std::map<std::string, int> id;
  auto node = [&](const std::string& name) {
    auto [it, added] = id.try_emplace(name, static_cast<int>(id.size()));
    if (added) {
      out.skeleton.nodes.push_back({it->second, out.joints[name].x(), out.joints[name].y(), 'E'});
      out.node_names.push_back(name);
    }
    return it->second;
  };
  std::map<std::string, bool> has_child;
  for (const auto& s : a.segments) {
    if (!s.bone) continue;
    has_child[s.parent] = true;
    Skeleton::Bone b;
    b.id = static_cast<int>(out.skeleton.bones.size());
    b.from = node(s.parent), b.to = node(s.name);
    b.path.resize(2, 2);
    b.path.row(0) = out.joints[s.parent].transpose(), b.path.row(1) = out.joints[s.name].transpose();
    out.skeleton.bones.push_back(b);
  }
  label_by_degree(out.skeleton);
  // A tip: the far end of the drawn capsule along its segment, or of a shape it carries at its end (a tuft).
  auto tip = [&](const std::string& name) {
    int i = segment_index(a, name);
    for (bool carried = true; carried;) {
      carried = false;
      for (size_t j = 0; j < n; ++j)
        if (!a.segments[j].bone && a.segments[j].parent == a.segments[i].name && a.segments[j].along == 1) {
          i = static_cast<int>(j), carried = true;
          break;
        }
    }
    const Eigen::Vector2d d = (ends.end[i] - ends.start[i]).normalized();
    const Eigen::Vector2d p = out.pixel(ends.end[i] + (a.segments[i].r1 + kOutline) * d);
    // Hidden when the silhouette goes on past it: drawn over, or inside another part.
    const Eigen::Vector2d past = p + 2.0 * d;
    const int x = static_cast<int>(past.x()), y = static_cast<int>(past.y());
    if (x >= 0 && y >= 0 && x < width && y < height && out.image.at<cv::Vec4b>(y, x)[3] > 127)
      out.hidden.push_back(name);
    return p;
  };
  out.head_tip = tip("nose"), out.tail_tip = tip("tail_tip");
  out.front_hooves = {tip("foot_front_near"), tip("foot_front_far")};
  out.hind_hooves = {tip("foot_hind_near"), tip("foot_hind_far")};
  for (const auto& s : a.segments)
    if (s.bone && !has_child[s.name] && s.name != "nose" && s.name != "tail_tip" && !is_foot(s.name))
      out.extras[s.name] = tip(s.name);
  for (const auto& s : a.segments)
    if (!s.bone && s.landmark) out.extras[s.name] = tip(s.name);
  return out;
}

cv::Mat leg_cuts(const Anatomy& a, const DrawnCharacter& drawn) {
  // Leg cuts, as a cut-out puppet is hinged: each near leg is cut free along the outer three pixels of its
  // outline wherever that lies over the body or a far leg (and a little past, so the cut opens into the
  // background), except over the top of its hip or shoulder, where it stays joined.
  const SegmentEnds ends = segment_ends(a);
  const size_t n = a.segments.size();
  const int S = kSupersample, width = drawn.image.cols, height = drawn.image.rows;
  const double k = drawn.scale * S;
  auto at = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d p = drawn.pixel(q) * S;
    return cv::Point2d(p.x(), p.y());
  };
  auto cover = [&](auto&& keep, double grow) {
    cv::Mat m(height * S, width * S, CV_8U, cv::Scalar(0));
    for (size_t i = 0; i < n; ++i)
      if (keep(a.segments[i]))
        capsule(m, at(ends.start[i]), at(ends.end[i]), a.segments[i].r0 * k + grow, a.segments[i].r1 * k + grow, 255);
    return m;
  };
  const double band = kOutline * k;
  cv::Mat under;
  cv::dilate(cover([](const auto& s) { return s.layer != Layer::Near; }, band), under,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {6 * S + 1, 6 * S + 1}));
  cv::Mat cuts(height * S, width * S, CV_8U, cv::Scalar(0));
  for (const std::string leg : {"front_near", "hind_near"}) {
    auto in_leg = [&](const Anatomy::Segment& s) {
      return s.name.size() > leg.size() && s.name.compare(s.name.size() - leg.size(), leg.size(), leg) == 0;
    };
    cv::Mat outline = cover(in_leg, band) & ~cover(in_leg, band - 3.0 * S) & under;
    const int top = segment_index(a, (leg == "front_near" ? "shoulder_" : "stifle_") + leg);
    const int hinge = static_cast<int>(at(ends.start[top]).y + 0.25 * a.segments[top].r0 * k);
    outline.rowRange(0, std::clamp(hinge, 0, outline.rows)).setTo(0);
    cuts |= outline;
  }
  cv::Mat out;
  cv::resize(cuts, out, {width, height}, 0, 0, cv::INTER_AREA);
  return out > 0;
}

std::string landmarks_to_json(const DrawnCharacter& c) {
  auto pt = [](const Eigen::Vector2d& p) { return nlohmann::json::array({p.x(), p.y()}); };
  auto pts = [&](const std::vector<Eigen::Vector2d>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : v) a.push_back(pt(p));
    return a;
  };
  auto named = [&](const std::map<std::string, Eigen::Vector2d>& m) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& [name, p] : m) o[name] = pt(p);
    return o;
  };
  return nlohmann::json{{"format", "retarget2d.landmarks/1"},
                        {"width", c.image.cols},
                        {"height", c.image.rows},
                        {"facing", "right"},
                        {"head_tip", pt(c.head_tip)},
                        {"tail_tip", pt(c.tail_tip)},
                        {"front_hooves", pts(c.front_hooves)},
                        {"hind_hooves", pts(c.hind_hooves)},
                        {"extras", named(c.extras)},
                        {"hidden", c.hidden},
                        {"joints", named(c.joints)}}
      .dump(1);
}

} // namespace retarget2d
