#include "retarget2d/io/joints_json.h"

#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/io/text_file.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace retarget2d {
namespace {

double rounded(double x) {
  return std::round(x * 1000) / 1000;
}

} // namespace

std::string joints_to_json(const MotionJoints& m) {
  nlohmann::json segments = nlohmann::json::array(), joints = nlohmann::json::array(), seams = nlohmann::json::array();
  const int P = m.parts.size() > 0 ? m.parts.maxCoeff() + 1 : 0;
  std::vector<std::vector<int>> faces(static_cast<size_t>(P));
  for (Eigen::Index f = 0; f < m.parts.size(); ++f)
    faces[static_cast<size_t>(m.parts(f))].push_back(static_cast<int>(f));
  for (int p = 0; p < P; ++p) segments.push_back({{"id", p}, {"faces", faces[static_cast<size_t>(p)]}});
  for (const auto& b : m.borders)
    (b.joint ? joints : seams)
        .push_back({{"x", rounded(b.point.x())},
                    {"y", rounded(b.point.y())},
                    {"segments", {b.a, b.b}},
                    {"length", rounded(b.length)},
                    {"thickness", rounded(b.thickness)}});
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& P2 : m.tracks) {
    nlohmann::json f = nlohmann::json::array();
    for (Eigen::Index n = 0; n < P2.rows(); ++n) f.push_back({rounded(P2(n, 0)), rounded(P2(n, 1))});
    frames.push_back(f);
  }
  const nlohmann::json out{{"format", "retarget2d.joints/1"},
                           {"segments", segments},
                           {"joints", joints},
                           {"seams", seams},
                           {"skeleton", nlohmann::json::parse(skeleton_to_json(m.corrected.skeleton))},
                           {"frame_used", m.distance.frame_used},
                           {"frames", frames}};
  return out.dump();
}

void write_joints(const MotionJoints& joints, const std::string& path) {
  write_text(joints_to_json(joints), path);
}

} // namespace retarget2d
