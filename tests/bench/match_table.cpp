// The matching accuracy table: for every public pair of ../shared/data/landmarks/pairs.json, the share of
// landmarks matched right by the default matcher, scored exactly as ../shared/tools/match_accuracy.py does
// (the reference node nearest each landmark, within 8 % of the reference's size, must be matched to a
// target node whose nearest target landmark is of the same kind and within 10 % of the target's size; a
// kind counts at most as often as both characters have it), with the match's confidence and the paper's
// measure C. Also the project's six pairs (horse to camel, goat, deer; panther to cat, lion, wolf).
//   match_table [DATA]
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/matching/match_skeletons.h"
#include "retarget2d/matching/paper_matcher.h"
#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/match_overlay.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "support/match_score.h"
#include "support/test_support.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

using namespace retarget2d;
using test::drawn_side;
using test::score_match;
using test::Side;

namespace {

// How far the skeleton of the transformed drawing is from the drawing's skeleton transformed (k as
// transformed_side()): whether the graphs have the same node and bone counts, and the largest distance from a
// node to the nearest node of the other, in % of the size. What the matcher's invariance rests on.
std::pair<bool, double> skeleton_drift(const Side& one, const Side& other, int k) {
  const Skeleton &a = one.skeleton, &b = other.skeleton;
  double worst = 0;
  for (const auto& n : a.nodes) {
    const Eigen::Vector2d p = test::transformed_point({n.x, n.y}, k, one.mask.cols, one.mask.rows);
    double nearest = INFINITY;
    for (const auto& m : b.nodes) nearest = std::min(nearest, (Eigen::Vector2d(m.x, m.y) - p).norm());
    worst = std::max(worst, nearest);
  }
  return {a.nodes.size() == b.nodes.size() && a.bones.size() == b.bones.size(), 100 * worst / one.size};
}

// Overlays of every default match, for RETARGET2D_ARTIFACTS.
std::vector<cv::Mat> overlays;
std::vector<std::string> captions;

// Confidence of every scored landmark's pair, right or wrong, for the ranking.
std::vector<std::pair<double, bool>> ranked;

// (right, reachable) as match_accuracy.py's score(), the landmarks' confidences kept for the ranking.
std::pair<int, int> score(const SkeletonMatch& m, const Side& ref, const Side& tgt) {
  return score_match(m, ref, tgt, &ranked);
}

// Body-plan tips right (the matcher's first step): each landmark's tip of the same kind in the plan (the
// head tip, the tail tip, one of the front or hind feet) within 8 % of the size.
std::pair<int, int> plan_tips(const Side& side) {
  const BodyPlan plan = body_plan(side.skeleton);
  auto near = [&](int n, const Eigen::Vector2d& p) {
    return n >= 0 && (Eigen::Vector2d(side.skeleton.nodes[static_cast<size_t>(n)].x,
                                      side.skeleton.nodes[static_cast<size_t>(n)].y) -
                      p)
                             .norm() < 0.08 * side.size;
  };
  int right = 0, total = 0;
  for (const auto& [kind, p] : side.marks.items) {
    const std::vector<int> tips = kind == "head"    ? std::vector<int>{plan.head_tip}
                                  : kind == "tail"  ? std::vector<int>{plan.tail_tip}
                                  : kind == "front" ? plan.front_feet
                                                    : plan.hind_feet;
    right += std::any_of(tips.begin(), tips.end(), [&](int n) { return near(n, p); }), ++total;
  }
  return {right, total};
}

// How the confidence ranks the landmarks' pairs of `what`.
void rank_report(const std::vector<std::pair<double, bool>>& ranked, const char* what) {
  const test::ConfidenceRanking c = test::rank_confidence(ranked);
  std::printf("confidence ranks right above wrong with probability %.2f (%d landmarks, %s; %d of the %d wrong "
              "below the median)\n",
              c.probability, c.landmarks, what, c.below_median, c.wrong);
}

double match_ms = 0;
int matches = 0;

// Right and reachable landmarks per matcher column: paper step 1, step 2, both, and the default matcher.
struct Totals {
  int right[4] = {0, 0, 0, 0}, reach = 0;
};

void row(const std::string& a, const std::string& b, const Side& ref, const Side& tgt, Totals& totals) {
  MatchOptions step1, step2;
  step1.eta = 1, step1.gamma = 0;
  step2.eta = 0, step2.gamma = 1;
  const SkeletonMatch paper[3] = {match_skeletons_paper(ref.skeleton, tgt.skeleton, step1),
                                  match_skeletons_paper(ref.skeleton, tgt.skeleton, step2),
                                  match_skeletons_paper(ref.skeleton, tgt.skeleton)};
  const auto t0 = std::chrono::steady_clock::now();
  const SkeletonMatch m = match_skeletons(ref.skeleton, tgt.skeleton);
  match_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(), ++matches;
  if (std::getenv("DEBUG"))
    std::printf("  plans: feet front %zu/%zu hind %zu/%zu, head %d/%d tail %d/%d\n", m.reference_plan.front_feet.size(),
                m.target_plan.front_feet.size(), m.reference_plan.hind_feet.size(), m.target_plan.hind_feet.size(),
                m.reference_plan.head_tip, m.target_plan.head_tip, m.reference_plan.tail_tip, m.target_plan.tail_tip);
  const auto [r, n] = score(m, ref, tgt);
  int p[3];
  const size_t keep = ranked.size();
  for (int k = 0; k < 3; ++k) p[k] = score(paper[k], ref, tgt).first;
  ranked.resize(keep); // the ranking is the default matcher's
  for (int k = 0; k < 3; ++k) totals.right[k] += p[k];
  totals.right[3] += r, totals.reach += n;
  if (std::getenv("RETARGET2D_ARTIFACTS")) {
    overlays.push_back(match_overlay(ref.picture, ref.skeleton, tgt.picture, tgt.skeleton, m, 450));
    auto short_name = [](const std::string& key) { return key.substr(0, key.find_last_of('.')); };
    captions.push_back(short_name(a) + " > " + short_name(b) + " " + std::to_string(r) + "/" + std::to_string(n));
  }
  std::printf("%-26s %-26s %2d %5.0f %% %5.0f %% %5.0f %% %5.0f %%  %5.2f  %5.1f %%\n", a.c_str(), b.c_str(), n,
              n ? 100.0 * p[0] / n : 0.0, n ? 100.0 * p[1] / n : 0.0, n ? 100.0 * p[2] / n : 0.0,
              n ? 100.0 * r / n : 0.0, m.confidence, 100 * paper[2].measure_c);
}

void header(const char* title) {
  std::printf("%s\n%-26s %-26s %2s %7s %7s %7s %7s  %5s  %7s\n", title, "reference", "target", "n", "step1", "step2",
              "paper", "default", "conf", "paper C");
}

void footer(const char* what, const Totals& t) {
  auto share = [&](int k) { return t.reach ? 100.0 * t.right[k] / t.reach : 0.0; };
  std::printf("%-53s %2d %5.1f %% %5.1f %% %5.1f %% %5.1f %%   (%d/%d by the default matcher)\n\n", what, t.reach,
              share(0), share(1), share(2), share(3), t.right[3], t.reach);
}

} // namespace

int main(int argc, char** argv) {
  const auto found = argc > 1 ? std::optional<std::string>(argv[1]) : test::shared_data();
  Totals six;
  header("the project's six pairs (landmarks right, in %)");
  for (const auto& [a, b] : paper_pairs()) row(a, b, drawn_side(a), drawn_side(b), six);
  footer("six pairs", six);
  // Randomised populations: the same six pairs with each character drawn with new proportions and pose
  // (seeds 1 to 4: legs, thickness, neck, head, short or no tails, standing to galloping).
  Totals random;
  std::printf("randomised populations (seeds 1 to 4 of both characters)\n");
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (const auto& [a, b] : paper_pairs()) {
      const Side ra = drawn_side(a, seed), tb = drawn_side(b, seed + 10);
      const size_t keep = ranked.size(), shown = overlays.size();
      const SkeletonMatch m = match_skeletons(ra.skeleton, tb.skeleton);
      const auto [r, n] = score(m, ra, tb);
      ranked.resize(keep), overlays.resize(shown), captions.resize(shown);
      random.right[3] += r, random.reach += n;
    }
  std::printf("%-53s %2d default matcher %5.1f %% (%d/%d)\n\n", "randomised pairs", random.reach,
              random.reach ? 100.0 * random.right[3] / random.reach : 0.0, random.right[3], random.reach);
  // The body plan alone, on every animal with seeds 0 to 15 (the matcher's first step; a match needs both
  // plans right).
  std::pair<int, int> tips{0, 0};
  for (const std::string& animal : animal_names())
    for (unsigned seed = 0; seed < 16; ++seed) {
      const auto [r, n] = plan_tips(drawn_side(animal, seed));
      tips.first += r, tips.second += n;
    }
  std::printf("body-plan tips right: %d/%d (8 animals, seeds 0 to 15)\n", tips.first, tips.second);
  if (!found) {
    std::printf("public pairs: skipped (no ../shared/data)\n");
    return 0;
  }
  const std::string data = *found;
  const std::map<std::string, Side> sides = test::public_sides(data);
  const size_t first_public = ranked.size();
  Totals open;
  header("the public pairs of ../shared/data/landmarks (landmarks right, in %)");
  for (const auto& [a, b] : test::public_pairs(data)) row(a, b, sides.at(a), sides.at(b), open);
  footer("public pairs", open);
  tips = {0, 0};
  std::string missed;
  for (const auto& [key, side] : sides) {
    const auto [r, n] = plan_tips(side);
    tips.first += r, tips.second += n;
    if (r < n) missed += " " + key + " " + std::to_string(r) + "/" + std::to_string(n);
  }
  std::printf("body-plan tips right on the public drawings: %d/%d (short:%s)\n", tips.first, tips.second,
              missed.c_str());
  // Invariance on the real drawings: each matched to its own mirror image and to itself turned by 90 and
  // 180 degrees, the skeletons found anew from the flipped or turned masks.
  const char* name[3] = {"mirror", "turned 90", "turned 180"};
  for (int k = 0; k < 3; ++k) {
    std::map<std::string, Side> copies;
    int same_graph = 0;
    double drift = 0;
    for (const auto& [key, one] : sides) {
      const Side& other = copies.emplace(key, test::transformed_side(one, k)).first->second;
      const auto [same, d] = skeleton_drift(one, other, k);
      same_graph += same, drift = std::max(drift, d);
    }
    const test::OntoCopies m = test::match_onto_copies(sides, copies);
    std::printf("each public drawing onto itself %s: %d/%d (short:%s); its skeleton found anew has the same node "
                "and bone counts on %d of %zu, a node up to %.1f %% of the size from the nearest of the other\n",
                name[k], m.right, m.reach, m.short_of.c_str(), same_graph, sides.size(), drift);
  }
  // ... and to itself at half and double size (the skeleton found anew from the resampled drawing).
  for (const double factor : {0.5, 2.0}) {
    std::map<std::string, Side> copies;
    for (const auto& [key, one] : sides) copies.emplace(key, test::scaled_side(one, factor));
    const test::OntoCopies m = test::match_onto_copies(sides, copies);
    std::printf("each public drawing onto itself at %g times the size: %d/%d (short:%s)\n", factor, m.right, m.reach,
                m.short_of.c_str());
  }
  if (const char* dir = std::getenv("RETARGET2D_ARTIFACTS")) {
    cv::imwrite(std::string(dir) + "/matches.png", contact_sheet(overlays, captions, 3, 700));
    std::printf("overlays: %s/matches.png\n", dir);
  }
  rank_report(ranked, "all pairs");
  rank_report({ranked.begin() + static_cast<long>(first_public), ranked.end()}, "the public pairs");
  std::printf("matching: %.2f ms per pair of skeletons (mean of %d)\n", match_ms / std::max(1, matches), matches);
}
