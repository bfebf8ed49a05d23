#include "retarget2d/io/match_json.h"

#include "retarget2d/error.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/io/text_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace retarget2d {
namespace {

double rounded(double x) {
  return std::round(x * 1000) / 1000;
}

nlohmann::json body(const BodyPlan& p) {
  return {{"hind", {rounded(p.hind.x()), rounded(p.hind.y())}},
          {"front", {rounded(p.front.x()), rounded(p.front.y())}},
          {"down", {rounded(p.down.x()), rounded(p.down.y())}},
          {"confidence", rounded(p.confidence)}};
}

} // namespace

std::string match_to_json(const Skeleton& reference, const Skeleton& target, const SkeletonMatch& m,
                          const MatchOptions& o) {
  nlohmann::json pairs = nlohmann::json::array(), followers = nlohmann::json::array();
  for (const auto& p : m.pairs)
    pairs.push_back({{"reference", p.reference},
                     {"target", p.target},
                     {"step1", rounded(p.step1)},
                     {"step2", rounded(p.step2)},
                     {"score", rounded(p.score)},
                     {"confidence", rounded(p.confidence)},
                     {"shared", p.shared}});
  for (const auto& [t, f] : m.followers) followers.push_back({{"target", t}, {"follows", f}});
  const nlohmann::json out{
      {"format", "retarget2d.match/1"},
      {"reference", nlohmann::json::parse(skeleton_to_json(reference))},
      {"target", nlohmann::json::parse(skeleton_to_json(target))},
      {"matcher", m.matcher},
      {"weights", {{"eta", o.eta}, {"gamma", o.gamma}}},
      {"pairs", pairs},
      {"followers", followers},
      {"confidence", rounded(m.confidence)},
      {"measure_c", rounded(m.measure_c)},
      {"body", m.reference_plan.trunk.empty()
                   ? nlohmann::json(nullptr)
                   : nlohmann::json{{"reference", body(m.reference_plan)}, {"target", body(m.target_plan)}}}};
  return out.dump();
}

void write_match(const Skeleton& reference, const Skeleton& target, const SkeletonMatch& match,
                 const MatchOptions& options, const std::string& path) {
  write_text(match_to_json(reference, target, match, options), path);
}

std::vector<std::pair<int, int>> read_pairs(const std::string& path, const Skeleton& reference,
                                            const Skeleton& target) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception&) {
    throw InputError(path + ": not JSON");
  }
  if (!j.is_object() || !j.contains("pairs") || !j["pairs"].is_array()) throw InputError(path + ": no \"pairs\" list");
  auto id = [&](const nlohmann::json& v, const Skeleton& s, const char* side) {
    if (v.is_number_integer()) return v.get<int>();
    if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
      const Eigen::Vector2d p(v[0].get<double>(), v[1].get<double>());
      const Skeleton::Node* best = nullptr;
      for (const auto& n : s.nodes)
        if (!best || (Eigen::Vector2d(n.x, n.y) - p).norm() < (Eigen::Vector2d(best->x, best->y) - p).norm()) best = &n;
      if (best) return best->id;
    }
    throw InputError(path + ": a pair's " + side + " is neither a node id nor an [x, y] point");
  };
  std::vector<std::pair<int, int>> out;
  for (const auto& p : j["pairs"]) {
    if (!p.is_object() || !p.contains("reference") || !p.contains("target"))
      throw InputError(path + ": a pair without \"reference\" and \"target\"");
    out.emplace_back(id(p["reference"], reference, "reference"), id(p["target"], target, "target"));
  }
  return out;
}

} // namespace retarget2d
