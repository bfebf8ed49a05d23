#include "support/match_score.h"

#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace retarget2d::test {

Side side_of(const cv::Mat& mask, const Landmarks& marks, const cv::Mat& picture) {
  const cv::Rect box = cv::boundingRect(mask);
  return {skeleton_from_mask(mask), marks, static_cast<double>(std::max(box.width, box.height) - 1), picture, mask};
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
      std::printf("  %s: ref node %d (%.0f %.0f) -> target (%.0f %.0f) nearest landmark %s: %s\n", kind.c_str(),
                  best->id, best->x, best->y, q.x, q.y, near ? near->first.c_str() : "-", right ? "right" : "wrong");
    if (ranked) ranked->emplace_back(confidence[best->id], right);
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

} // namespace retarget2d::test
