#include "retarget2d/synth/anatomy.h"

#include <cmath>
#include <stdexcept>

namespace retarget2d {
namespace {

Eigen::Vector2d direction(double degrees) {
  const double t = degrees * M_PI / 180;
  return {std::cos(t), std::sin(t)};
}

} // namespace

int segment_index(const Anatomy& a, const std::string& name) {
  for (size_t i = 0; i < a.segments.size(); ++i)
    if (a.segments[i].name == name) return static_cast<int>(i);
  throw std::logic_error("anatomy of " + a.animal + " has no segment " + name);
}

bool is_foot(const std::string& name) {
  return name.rfind("foot_", 0) == 0;
}

SegmentEnds segment_ends(const Anatomy& a) {
  SegmentEnds e;
  std::map<std::string, int> index;
  for (const auto& s : a.segments) {
    Eigen::Vector2d start = a.hip;
    if (s.parent != "hip") {
      const int p = index.at(s.parent);
      const Eigen::Vector2d axis = e.end[p] - e.start[p];
      start = e.start[p] + s.along * axis;
      if (s.offset != 0 && axis.norm() > 0) start += s.offset * Eigen::Vector2d(axis.y(), -axis.x()).normalized();
    }
    index[s.name] = static_cast<int>(e.start.size());
    e.start.push_back(start);
    e.end.push_back(start + s.length * direction(s.angle));
  }
  return e;
}

std::map<std::string, Eigen::Vector2d> joint_positions(const Anatomy& a) {
  const SegmentEnds e = segment_ends(a);
  std::map<std::string, Eigen::Vector2d> p{{"hip", a.hip}};
  for (size_t i = 0; i < a.segments.size(); ++i)
    if (a.segments[i].bone) p[a.segments[i].name] = e.end[i];
  return p;
}

double ground_line(const Anatomy& a) {
  const SegmentEnds e = segment_ends(a);
  double ground = -INFINITY;
  for (size_t i = 0; i < a.segments.size(); ++i)
    if (is_foot(a.segments[i].name)) ground = std::max(ground, e.end[i].y() + a.segments[i].r1);
  return ground;
}

Anatomy posed(const Anatomy& rest, const Pose& pose) {
  Anatomy a = rest;
  a.hip += pose.shift;
  std::map<std::string, double> turn{{"hip", pose.pitch}};
  for (auto& s : a.segments) {
    const auto bend = pose.bend.find(s.name);
    const double t = turn.at(s.parent) + (bend == pose.bend.end() ? 0 : bend->second);
    turn[s.name] = t;
    s.angle += t;
    const auto stretch = pose.stretch.find(s.name);
    if (stretch != pose.stretch.end()) s.length *= stretch->second;
  }
  a.hip.y() += ground_line(rest) - ground_line(a);
  return a;
}

void stand_on_ground(Anatomy& a) {
  const SegmentEnds e = segment_ends(a);
  const double ground = ground_line(a);
  for (size_t i = 0; i < a.segments.size(); ++i) {
    if (!is_foot(a.segments[i].name)) continue;
    const double gap = ground - e.end[i].y() - a.segments[i].r1;
    // Up the leg to the first segment steep enough to lengthen without sliding the foot far.
    for (int j = static_cast<int>(i); j >= 0;) {
      const double down = std::sin(a.segments[j].angle * M_PI / 180);
      if (down > 0.5) {
        a.segments[j].length += gap / down;
        break;
      }
      j = a.segments[j].parent == "hip" ? -1 : segment_index(a, a.segments[j].parent);
    }
  }
}

} // namespace retarget2d
