#include "support/match_score.h"

#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace retarget2d::test {

Side side_of(const cv::Mat& mask, const Landmarks& marks, const cv::Mat& picture) {
  const cv::Rect box = cv::boundingRect(mask);
  return {skeleton_from_mask(mask), marks, static_cast<double>(std::max(box.width, box.height) - 1), picture, mask};
}

std::string public_drawing(const std::string& data, const std::string& key) {
  const std::string set = key.substr(0, key.find('/')), rest = key.substr(key.find('/') + 1);
  if (set == "glid") return data + "/characters/glid/" + rest;
  if (set == "mpeg7") return data + "/silhouettes/mpeg7/" + rest;
  return data + "/motion/sumner_gallop_2d/" + rest.substr(0, rest.find('/')) + "/image.png";
}

std::map<std::string, Side> public_sides(const std::string& data) {
  nlohmann::json marks;
  std::ifstream(data + "/landmarks/landmarks.json") >> marks;
  std::map<std::string, Side> sides;
  for (const auto& [key, v] : marks.items()) {
    Landmarks l;
    auto point = [&](const nlohmann::json& j, const std::string& kind) {
      if (j.is_array() && j.size() == 2 && j[0].is_number())
        l.items.push_back({kind, {j[0].get<double>(), j[1].get<double>()}});
    };
    point(v["head_tip"], "head");
    point(v["tail_tip"], "tail");
    for (const auto& p : v["front_hooves"]) point(p, "front");
    for (const auto& p : v["hind_hooves"]) point(p, "hind");
    const Image im = read_image(public_drawing(data, key));
    sides[key] = side_of(foreground_mask(im).coverage, l, im.bgra);
  }
  return sides;
}

std::vector<std::pair<std::string, std::string>> public_pairs(const std::string& data) {
  nlohmann::json marks, pairs;
  std::ifstream(data + "/landmarks/landmarks.json") >> marks;
  std::ifstream(data + "/landmarks/pairs.json") >> pairs;
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : pairs)
    if (marks.contains(p[0].get<std::string>()) && marks.contains(p[1].get<std::string>()))
      out.emplace_back(p[0], p[1]);
  return out;
}

Eigen::Vector2d transformed_point(const Eigen::Vector2d& p, int k, int w, int h) {
  return k == 0   ? Eigen::Vector2d(w - 1 - p.x(), p.y())
         : k == 1 ? Eigen::Vector2d(h - 1 - p.y(), p.x())
                  : Eigen::Vector2d(w - 1 - p.x(), h - 1 - p.y());
}

Side transformed_side(const Side& s, int k) {
  cv::Mat mask, picture;
  const auto apply = [k](const cv::Mat& in, cv::Mat& out) {
    if (in.empty()) return;
    if (k == 0) cv::flip(in, out, 1);
    if (k == 1) cv::rotate(in, out, cv::ROTATE_90_CLOCKWISE);
    if (k == 2) cv::rotate(in, out, cv::ROTATE_180);
  };
  apply(s.mask, mask), apply(s.picture, picture);
  Landmarks marks = s.marks;
  for (auto& [kind, p] : marks.items) p = transformed_point(p, k, s.mask.cols, s.mask.rows);
  return side_of(mask, marks, picture);
}

Side scaled_side(const Side& s, double factor) {
  const int interpolation = factor < 1 ? cv::INTER_AREA : cv::INTER_LINEAR;
  cv::Mat mask, picture;
  cv::resize(s.mask, mask, {}, factor, factor, interpolation);
  if (!s.picture.empty()) cv::resize(s.picture, picture, mask.size(), 0, 0, interpolation);
  Landmarks marks = s.marks;
  for (auto& [kind, p] : marks.items) p = (p.array() + 0.5) * factor - 0.5; // pixel centres
  return side_of(mask, marks, picture);
}

OntoCopies match_onto_copies(const std::map<std::string, Side>& sides, const std::map<std::string, Side>& copies) {
  OntoCopies out;
  for (const auto& [key, side] : sides) {
    const Side& copy = copies.at(key);
    const auto [r, n] = score_match(match_skeletons(side.skeleton, copy.skeleton), side, copy);
    out.right += r, out.reach += n;
    if (r < n) out.short_of += " " + key;
  }
  return out;
}

Side drawn_side(const std::string& animal, unsigned seed) {
  const DrawnCharacter c = draw_character(animal_anatomy(animal, seed), 1000);
  cv::Mat mask;
  cv::extractChannel(c.image, mask, 3);
  Landmarks l;
  l.items.push_back({"head", c.head_tip});
  if (std::find(c.hidden.begin(), c.hidden.end(), "tail_tip") == c.hidden.end())
    l.items.push_back({"tail", c.tail_tip});
  for (const auto& p : c.front_hooves) l.items.push_back({"front", p});
  for (const auto& p : c.hind_hooves) l.items.push_back({"hind", p});
  return side_of(mask, l, c.image); // the alpha: the drawing's coverage
}

std::pair<int, int> score_match(const SkeletonMatch& m, const Side& ref, const Side& tgt,
                                std::vector<std::pair<double, bool>>* ranked) {
  std::map<int, int> partner;
  std::map<int, double> confidence;
  for (const auto& p : m.pairs) partner[p.reference] = p.target, confidence[p.reference] = p.confidence;
  std::map<std::string, std::pair<int, int>> kinds;
  for (const auto& [kind, pt] : ref.marks.items) {
    auto& k = kinds[kind];
    ++k.first;
    const Skeleton::Node* best = nullptr;
    for (const auto& n : ref.skeleton.nodes)
      if (!best || (Eigen::Vector2d(n.x, n.y) - pt).norm() < (Eigen::Vector2d(best->x, best->y) - pt).norm()) best = &n;
    if (!best || (Eigen::Vector2d(best->x, best->y) - pt).norm() > 0.08 * ref.size || !partner.count(best->id)) {
      if (std::getenv("DEBUG") && best)
        std::printf("  %s: ref node %d (%.0f %.0f) %.0f px from it (8 %%: %.0f), %s\n", kind.c_str(), best->id, best->x,
                    best->y, (Eigen::Vector2d(best->x, best->y) - pt).norm(), 0.08 * ref.size,
                    partner.count(best->id) ? "matched" : "unmatched");
      continue;
    }
    const Skeleton::Node& q = node(tgt.skeleton, partner[best->id]);
    const std::pair<std::string, Eigen::Vector2d>* near = nullptr;
    for (const auto& it : tgt.marks.items)
      if (!near || (it.second - Eigen::Vector2d(q.x, q.y)).norm() < (near->second - Eigen::Vector2d(q.x, q.y)).norm())
        near = &it;
    const bool right =
        near && near->first == kind && (near->second - Eigen::Vector2d(q.x, q.y)).norm() <= 0.10 * tgt.size;
    k.second += right;
    if (std::getenv("DEBUG"))
      std::printf("  %s: ref node %d (%.0f %.0f) -> target (%.0f %.0f) nearest landmark %s: %s (confidence %.2f)\n",
                  kind.c_str(), best->id, best->x, best->y, q.x, q.y, near ? near->first.c_str() : "-",
                  right ? "right" : "wrong", confidence[best->id]);
    // Only kinds the target has: a tail the target's landmarks leave out can be matched right and still
    // lie nearest a foot landmark (the score leaves such kinds out too).
    const bool scored = std::any_of(tgt.marks.items.begin(), tgt.marks.items.end(),
                                    [&](const auto& it) { return it.first == kind; });
    if (ranked && scored) ranked->emplace_back(confidence[best->id], right);
  }
  int right = 0, reach = 0;
  for (const auto& [kind, k] : kinds) {
    int can = 0;
    for (const auto& it : tgt.marks.items) can += it.first == kind;
    can = std::min(k.first, can);
    reach += can, right += std::min(k.second, can);
  }
  return {right, reach};
}

ConfidenceRanking rank_confidence(const std::vector<std::pair<double, bool>>& ranked) {
  ConfidenceRanking out;
  out.landmarks = static_cast<int>(ranked.size());
  if (ranked.empty()) return out;
  double above = 0, both = 0;
  for (const auto& [c, right] : ranked)
    if (right)
      for (const auto& [d, other] : ranked)
        if (!other) above += c > d ? 1 : c == d ? 0.5 : 0, ++both;
  out.probability = both ? above / both : 1.0;
  std::vector<double> all;
  for (const auto& [c, right] : ranked) all.push_back(c);
  std::nth_element(all.begin(), all.begin() + static_cast<long>(all.size() / 2), all.end());
  const double median = all[all.size() / 2];
  for (const auto& [c, right] : ranked) out.wrong += !right, out.below_median += !right && c < median;
  return out;
}

} // namespace retarget2d::test
