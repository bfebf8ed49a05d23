#include "retarget2d/io/skeleton_json.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/text_file.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <queue>
#include <set>
#include <sstream>

namespace retarget2d {

std::string skeleton_to_json(const Skeleton& skeleton) {
  nlohmann::json nodes = nlohmann::json::array(), bones = nlohmann::json::array();
  for (const auto& n : skeleton.nodes) {
    nlohmann::json j{{"id", n.id}, {"x", n.x}, {"y", n.y}, {"label", std::string(1, n.label)}};
    if (n.radius > 0) j["radius"] = n.radius;
    nodes.push_back(j);
  }
  for (const auto& b : skeleton.bones) {
    nlohmann::json path = nlohmann::json::array();
    for (Eigen::Index i = 0; i < b.path.rows(); ++i) path.push_back({b.path(i, 0), b.path(i, 1)});
    nlohmann::json j{{"id", b.id}, {"from", b.from}, {"to", b.to}, {"path", path}, {"length", bone_length(b)}};
    if (b.radius.size() == b.path.rows() && b.radius.size() > 0)
      j["radius"] = std::vector<double>(b.radius.data(), b.radius.data() + b.radius.size());
    bones.push_back(j);
  }
  return nlohmann::json{{"format", "retarget2d.skeleton/1"}, {"nodes", nodes}, {"bones", bones}}.dump(1);
}

void write_skeleton(const Skeleton& skeleton, const std::string& path) {
  write_text(skeleton_to_json(skeleton), path);
}

Skeleton skeleton_from_json(const std::string& text, const std::string& name) {
  auto fail = [&](const std::string& what) { return InputError(name + ": " + what); };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    throw fail("not JSON");
  }
  if (!j.is_object() || j.value("format", "") != "retarget2d.skeleton/1")
    throw fail("not a retarget2d.skeleton/1 file (its \"format\" says otherwise)");
  if (!j.contains("nodes") || !j["nodes"].is_array() || j["nodes"].empty()) throw fail("no nodes");
  if (!j.contains("bones") || !j["bones"].is_array()) throw fail("no bones list");
  auto number = [&](const nlohmann::json& v, const std::string& what) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw fail(what + " is not a finite number");
    return v.get<double>();
  };
  Skeleton s;
  std::map<int, Eigen::RowVector2d> at;
  for (const auto& n : j["nodes"]) {
    if (!n.is_object() || !n.contains("id") || !n["id"].is_number_integer()) throw fail("a node without an integer id");
    Skeleton::Node node;
    node.id = n["id"];
    const std::string where = "node " + std::to_string(node.id);
    if (at.count(node.id)) throw fail("two nodes have id " + std::to_string(node.id));
    node.x = number(n.value("x", nlohmann::json()), where + " x");
    node.y = number(n.value("y", nlohmann::json()), where + " y");
    const std::string label = n.value("label", "E");
    if (label != "A" && label != "C" && label != "E") throw fail(where + " has label '" + label + "' (A, C or E)");
    node.label = label[0];
    if (n.contains("radius")) node.radius = number(n["radius"], where + " radius");
    at[node.id] = {node.x, node.y};
    s.nodes.push_back(node);
  }
  std::set<int> bone_ids;
  for (const auto& b : j["bones"]) {
    if (!b.is_object() || !b.contains("from") || !b.contains("to") || !b["from"].is_number_integer() ||
        !b["to"].is_number_integer())
      throw fail("a bone without integer from and to");
    Skeleton::Bone bone;
    bone.id = b.value("id", static_cast<int>(s.bones.size()));
    if (!bone_ids.insert(bone.id).second) throw fail("two bones have id " + std::to_string(bone.id));
    bone.from = b["from"], bone.to = b["to"];
    const std::string where = "bone " + std::to_string(bone.id);
    if (!at.count(bone.from) || !at.count(bone.to))
      throw fail(where + " joins node " + std::to_string(at.count(bone.from) ? bone.to : bone.from) +
                 ", which does not exist");
    if (b.contains("path") && b["path"].is_array() && b["path"].size() >= 2) {
      bone.path.resize(static_cast<Eigen::Index>(b["path"].size()), 2);
      for (size_t i = 0; i < b["path"].size(); ++i) {
        const auto& p = b["path"][i];
        if (!p.is_array() || p.size() != 2) throw fail(where + " has a path point that is not [x, y]");
        bone.path.row(static_cast<Eigen::Index>(i)) << number(p[0], where + " path"), number(p[1], where + " path");
      }
    } else {
      bone.path.resize(2, 2);
      bone.path.row(0) = at[bone.from], bone.path.row(1) = at[bone.to];
    }
    if (b.contains("radius") && b["radius"].is_array() && b["radius"].size() == b["path"].size()) {
      bone.radius.resize(bone.path.rows());
      for (Eigen::Index i = 0; i < bone.path.rows(); ++i) bone.radius(i) = number(b["radius"][i], where + " radius");
    }
    s.bones.push_back(bone);
  }
  // One connected graph: every node reached from the first through the bones.
  std::map<int, std::vector<int>> adj;
  for (const auto& b : s.bones) adj[b.from].push_back(b.to), adj[b.to].push_back(b.from);
  std::set<int> seen{s.nodes.front().id};
  std::queue<int> q;
  q.push(s.nodes.front().id);
  while (!q.empty()) {
    const int u = q.front();
    q.pop();
    for (const int v : adj[u])
      if (seen.insert(v).second) q.push(v);
  }
  if (seen.size() != s.nodes.size()) {
    for (const auto& n : s.nodes)
      if (!seen.count(n.id))
        throw fail("not connected: node " + std::to_string(n.id) + " cannot be reached from node " +
                   std::to_string(s.nodes.front().id));
  }
  return s;
}

Skeleton read_skeleton(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": no such file");
  std::stringstream ss;
  ss << f.rdbuf();
  return skeleton_from_json(ss.str(), path);
}

void check_inside(const Skeleton& skeleton, const cv::Mat& mask, double tolerance, const std::string& name) {
  // Distance from every pixel to the shape: distanceTransform measures to the nearest zero pixel.
  cv::Mat outside, dist;
  cv::compare(mask, 0, outside, cv::CMP_EQ);
  cv::distanceTransform(outside, dist, cv::DIST_L2, 3);
  auto far_outside = [&](double x, double y) {
    const int xi = static_cast<int>(std::floor(x)), yi = static_cast<int>(std::floor(y));
    if (xi < 0 || yi < 0 || xi >= mask.cols || yi >= mask.rows) {
      const double dx = std::max({0.0, -x, x - mask.cols}), dy = std::max({0.0, -y, y - mask.rows});
      return std::hypot(dx, dy) > tolerance;
    }
    return dist.at<float>(yi, xi) > tolerance;
  };
  for (const auto& n : skeleton.nodes)
    if (far_outside(n.x, n.y))
      throw InputError(name + ": node " + std::to_string(n.id) + " (" + std::to_string(n.x) + ", " +
                       std::to_string(n.y) + ") lies outside the character");
  for (const auto& b : skeleton.bones)
    for (Eigen::Index i = 0; i < b.path.rows(); ++i)
      if (far_outside(b.path(i, 0), b.path(i, 1)))
        throw InputError(name + ": bone " + std::to_string(b.id) + " runs outside the character");
}

} // namespace retarget2d
