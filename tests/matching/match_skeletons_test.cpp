#include "retarget2d/error.h"
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/matching/match_skeletons.h"
#include "retarget2d/matching/paper_matcher.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "support/match_score.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>
#include <map>

using namespace retarget2d;

namespace {

Skeleton skeleton_of(const std::string& animal, unsigned seed = 0) {
  const DrawnCharacter c = draw_character(animal_anatomy(animal, seed), 800);
  cv::Mat mask;
  cv::extractChannel(c.image, mask, 3);
  return skeleton_from_mask(mask > 127);
}

// The same skeleton seen in a mirror (x -> width - x), node ids kept.
Skeleton mirrored(Skeleton s, double width) {
  for (auto& n : s.nodes) n.x = width - n.x;
  for (auto& b : s.bones) b.path.col(0) = width - b.path.col(0).array();
  return s;
}

// The same skeleton turned by 90 degrees k times about the origin.
Skeleton turned(Skeleton s, int k) {
  for (int i = 0; i < k; ++i) {
    for (auto& n : s.nodes) n = {n.id, -n.y, n.x, n.label, n.radius};
    for (auto& b : s.bones) {
      const Eigen::VectorXd x = b.path.col(0);
      b.path.col(0) = -b.path.col(1);
      b.path.col(1) = x;
    }
  }
  return s;
}

// Share of the reference's nodes matched to the node with the same id.
double to_itself(const SkeletonMatch& m, const Skeleton& s) {
  int same = 0;
  for (const auto& p : m.pairs) same += p.reference == p.target;
  return same / static_cast<double>(s.nodes.size());
}

} // namespace

TEST(MatchSkeletons, EveryCharacterMatchesItsMirrorImageAndItselfTurned) {
  double mirror = 0, quarter = 0, half = 0;
  int n = 0;
  for (const std::string& animal : animal_names()) {
    const Skeleton s = skeleton_of(animal);
    const double m = to_itself(match_skeletons(s, mirrored(s, 800)), s);
    const double q = to_itself(match_skeletons(s, turned(s, 1)), s);
    const double h = to_itself(match_skeletons(s, turned(s, 2)), s);
    std::cout << animal << ": mirror " << m << ", turned 90 degrees " << q << ", 180 degrees " << h << "\n";
    mirror += m, quarter += q, half += h, ++n;
  }
  std::cout << "mean: mirror " << mirror / n << ", turned 90 " << quarter / n << ", 180 " << half / n << "\n";
  // Measured: 1.0 for the mirror and both turns on all eight (the frame comes from the structure; the
  // upright prior only breaks near-ties).
  EXPECT_GE(mirror / n, 0.99);
  EXPECT_GE(quarter / n, 0.95);
  EXPECT_GE(half / n, 0.95);
}

TEST(MatchSkeletons, PairsGivenByHandAreKept) {
  const Skeleton a = skeleton_of("horse"), b = skeleton_of("camel");
  MatchOptions o;
  o.fixed = {{a.nodes[0].id, b.nodes[1].id}};
  const SkeletonMatch m = match_skeletons(a, b, o);
  bool kept = false;
  for (const auto& p : m.pairs) kept = kept || (p.reference == a.nodes[0].id && p.target == b.nodes[1].id);
  EXPECT_TRUE(kept);
  o.fixed = {{12345, b.nodes[1].id}};
  EXPECT_THROW(match_skeletons(a, b, o), InputError);
}

TEST(MatchSkeletons, EveryPairHasScoresAndAConfidenceAndNoNodeIsUsedTwice) {
  const Skeleton a = skeleton_of("panther"), b = skeleton_of("lion");
  const SkeletonMatch m = match_skeletons(a, b);
  ASSERT_FALSE(m.pairs.empty());
  std::map<int, int> used_a, used_b;
  for (const auto& p : m.pairs) {
    EXPECT_GE(p.step1, 1);
    EXPECT_LE(p.step1, 5);
    EXPECT_GE(p.step2, 1);
    EXPECT_LE(p.step2, 5);
    EXPECT_GE(p.confidence, 0);
    EXPECT_LE(p.confidence, 1);
    EXPECT_EQ(++used_a[p.reference], 1);
    if (!p.shared) {
      EXPECT_EQ(++used_b[p.target], 1);
    }
  }
  // A shared pair's target is an unshared pair's; every target node is matched or follows a matched one.
  for (const auto& p : m.pairs)
    if (p.shared) {
      EXPECT_EQ(used_b.count(p.target), 1u) << p.reference;
    }
  EXPECT_EQ(used_b.size() + m.followers.size(), b.nodes.size());
}

// The same skeleton with connection node `c` dissolved into one bone.
Skeleton without(Skeleton s, int c) {
  std::vector<Skeleton::Bone> at, rest;
  for (const auto& b : s.bones) (b.from == c || b.to == c ? at : rest).push_back(b);
  EXPECT_EQ(at.size(), 2u);
  Skeleton::Bone x = at[0], y = at[1];
  if (x.from == c) std::swap(x.from, x.to), x.path = x.path.colwise().reverse().eval();
  if (y.to == c) std::swap(y.from, y.to), y.path = y.path.colwise().reverse().eval();
  Skeleton::Bone joined = x;
  joined.to = y.to;
  joined.path.resize(x.path.rows() + y.path.rows() - 1, 2);
  joined.path << x.path, y.path.bottomRows(y.path.rows() - 1);
  joined.radius.resize(0);
  rest.push_back(joined);
  for (size_t k = 0; k < rest.size(); ++k) rest[k].id = static_cast<int>(k);
  s.bones = rest;
  s.nodes.erase(std::find_if(s.nodes.begin(), s.nodes.end(), [&](const auto& n) { return n.id == c; }));
  return s;
}

TEST(MatchSkeletons, AReferenceNodeTheTargetLacksGoesWithItsLimb) {
  const Skeleton a = skeleton_of("horse");
  const BodyPlan plan = body_plan(a);
  int c = -1;
  for (size_t n = 0; n < a.nodes.size() && c < 0; ++n)
    if (a.nodes[n].label == 'C' && plan.role[n] == Role::FrontLeg) c = a.nodes[n].id;
  ASSERT_GE(c, 0);
  const Skeleton b = without(a, c);
  const SkeletonMatch m = match_skeletons(a, b);
  std::map<int, size_t> ia, ib;
  for (size_t n = 0; n < a.nodes.size(); ++n) ia[a.nodes[n].id] = n;
  for (size_t n = 0; n < b.nodes.size(); ++n) ib[b.nodes[n].id] = n;
  // Every reference node is paired (the target lacks only c), and a shared pair stays within its limb.
  EXPECT_EQ(m.pairs.size(), a.nodes.size());
  int shared = 0;
  for (const auto& p : m.pairs)
    if (p.shared) {
      EXPECT_EQ(m.target_plan.role[ib.at(p.target)], m.reference_plan.role[ia.at(p.reference)]);
      ++shared;
    }
  EXPECT_GE(shared, 1);
}

// The cat drawn with seed 12 shows one front leg (the other is behind it): the panther's second front foot
// goes with that one, as a shared pair, rather than unmatched. Randomised pairs: 113 -> 122 of 134.
TEST(MatchSkeletons, AReferenceFootTheTargetDrawsBehindAnotherGoesWithIt) {
  const Skeleton a = skeleton_of("panther", 2), b = skeleton_of("cat", 12);
  const SkeletonMatch m = match_skeletons(a, b);
  ASSERT_EQ(m.reference_plan.front_feet.size(), 2u);
  ASSERT_EQ(m.target_plan.front_feet.size(), 1u);
  const int foot = b.nodes[static_cast<size_t>(m.target_plan.front_feet[0])].id;
  int onto = 0, shared = 0;
  for (const int f : m.reference_plan.front_feet)
    for (const auto& p : m.pairs)
      if (p.reference == a.nodes[static_cast<size_t>(f)].id) onto += p.target == foot, shared += p.shared;
  EXPECT_EQ(onto, 2);
  EXPECT_EQ(shared, 1);
}

// The population test: the paper's six pairs with both characters drawn anew (seeds 1 to 4 and 11 to
// 14: thick legs, long necks, short or no tails, standing to galloping), scored as the shared accuracy tool
// scores. Measured 122/134 (91.0 %; match_table prints it): the goal is 90 %.
TEST(MatchSkeletons, RandomisedPopulationsMatchNineInTen) {
  int right = 0, reach = 0;
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (const auto& [a, b] : paper_pairs()) {
      const test::Side ra = test::drawn_side(a, seed), tb = test::drawn_side(b, seed + 10);
      const auto [r, n] = test::score_match(match_skeletons(ra.skeleton, tb.skeleton), ra, tb);
      right += r, reach += n;
    }
  std::cout << "randomised pairs: " << right << "/" << reach << " landmarks right\n";
  EXPECT_GE(right, 0.9 * reach);
}

TEST(MatchSkeletons, SkeletonsWithoutJunctionsStillGetABestEffortMatch) {
  Skeleton stick;
  stick.nodes = {{0, 0, 0, 'E', 2}, {1, 50, 0, 'C', 2}, {2, 100, 0, 'E', 2}};
  Skeleton::Bone b0, b1;
  b0.id = 0, b0.from = 0, b0.to = 1, b0.path = (Eigen::MatrixX2d(2, 2) << 0, 0, 50, 0).finished();
  b1.id = 1, b1.from = 1, b1.to = 2, b1.path = (Eigen::MatrixX2d(2, 2) << 50, 0, 100, 0).finished();
  stick.bones = {b0, b1};
  const SkeletonMatch m = match_skeletons(stick, skeleton_of("horse"));
  EXPECT_FALSE(m.pairs.empty());
}

// The paper's six pairs on the project's characters, scored as ../shared/tools/match_accuracy.py scores.
TEST(MatchSkeletons, ThePapersSixPairsOnTheProjectsCharacters) {
  int right = 0, total = 0;
  for (const auto& [a, b] : paper_pairs()) {
    const test::Side ra = test::drawn_side(a), tb = test::drawn_side(b);
    const auto [r, n] = test::score_match(match_skeletons(ra.skeleton, tb.skeleton), ra, tb);
    std::cout << a << " to " << b << ": " << r << "/" << n << "\n";
    EXPECT_GE(r, 0.95 * n) << a << " to " << b; // the goal on every pair
    right += r, total += n;
  }
  std::cout << "six pairs: " << right << "/" << total << "\n"; // measured 36/36
}

// The invariance: each public drawing matched to its own mirror image scores every landmark, and
// to itself turned by 90 or 180 degrees at least 95 %, the skeletons found anew from the transformed
// drawings (what the matcher's invariance rests on: a skeleton that transforms with the drawing).
TEST(MatchSkeletons, EveryPublicDrawingMatchesItsMirrorImageAndItselfTurned) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const char* name[3] = {"mirror", "turned 90", "turned 180"};
  const std::map<std::string, test::Side> sides = test::public_sides(data);
  for (int k = 0; k < 3; ++k) {
    std::map<std::string, test::Side> copies;
    for (const auto& [key, side] : sides) copies.emplace(key, test::transformed_side(side, k));
    const test::OntoCopies m = test::match_onto_copies(sides, copies);
    std::cout << name[k] << ": " << m.right << "/" << m.reach << " (short:" << m.short_of << ")\n";
    // Measured 137/137, 134/137 and 131/137 (the turns: the GLID deer, camel-1 at 180 degrees).
    EXPECT_GE(m.right, (k == 0 ? 1.0 : 0.95) * m.reach) << name[k];
  }
}

// A drawing resized matches itself: the same drawing at half and at double size, its skeleton found anew
// (the graph itself may gain or lose a connection node or a short branch at another size).
TEST(MatchSkeletons, EveryPublicDrawingMatchesItselfAtHalfAndDoubleSize) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const std::map<std::string, test::Side> sides = test::public_sides(data);
  for (const double factor : {0.5, 2.0}) {
    std::map<std::string, test::Side> copies;
    for (const auto& [key, side] : sides) copies.emplace(key, test::scaled_side(side, factor));
    const test::OntoCopies m = test::match_onto_copies(sides, copies);
    std::cout << factor << " times the size: " << m.right << "/" << m.reach << " (short:" << m.short_of << ")\n";
    // Measured 130/137 and 129/137 (camel-1, camel-2, cattle-3, cattle-4, deer-4, Sumner's camel).
    EXPECT_GE(m.right, 0.9 * m.reach) << factor;
  }
}

// The confidence: on the public pairs, the wrong matches are mostly the low-confidence ones.
TEST(MatchSkeletons, OnThePublicPairsTheWrongMatchesAreMostlyTheLowConfidenceOnes) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const std::map<std::string, test::Side> sides = test::public_sides(data);
  std::vector<std::pair<double, bool>> ranked;
  for (const auto& [a, b] : test::public_pairs(data))
    test::score_match(match_skeletons(sides.at(a).skeleton, sides.at(b).skeleton), sides.at(a), sides.at(b), &ranked);
  const test::ConfidenceRanking c = test::rank_confidence(ranked);
  ASSERT_GT(c.landmarks, 0);
  std::cout << c.wrong << " wrong of " << c.landmarks << ", " << c.below_median << " below the median confidence; "
            << "right above wrong with probability " << c.probability << "\n";
  // Measured: 6 wrong of 116, 4 below the median; probability 0.69 (match_table prints the same).
  EXPECT_GT(2 * c.below_median, c.wrong);
  EXPECT_GE(c.probability, 0.65);
}

TEST(PaperMatcher, PairsAreOneToOneWithinALabelAndScoredFiveToOne) {
  const Skeleton a = skeleton_of("horse"), b = skeleton_of("deer");
  const SkeletonMatch m = match_skeletons_paper(a, b);
  EXPECT_EQ(m.matcher, "paper");
  ASSERT_FALSE(m.pairs.empty());
  std::map<int, int> used;
  for (const auto& p : m.pairs) {
    EXPECT_EQ(node(a, p.reference).label, node(b, p.target).label) << "labels are the paper's groups";
    EXPECT_EQ(++used[p.target], 1);
    EXPECT_GE(p.step1, 1);
    EXPECT_LE(p.step1, 5);
    EXPECT_GE(p.step2, 1);
    EXPECT_LE(p.step2, 5);
  }
  EXPECT_GT(m.measure_c, 0);
  EXPECT_LE(m.measure_c, 1);
}

TEST(PaperMatcher, ADrawingMatchedToItselfMatchesEveryNodeToItself) {
  for (const std::string animal : {"horse", "panther"}) {
    const Skeleton s = skeleton_of(animal);
    EXPECT_GE(to_itself(match_skeletons_paper(s, s), s), 0.9) << animal;
  }
}

// A deer drawn with its hind legs glued from the hip down to the knees (seed 15): its hip is a bend of
// the skeleton, not a junction, and the trunk must still run from there to the shoulder. Before such
// bends could end a trunk, the plan stood the deer on its antlers.
TEST(BodyPlan, AHipWhoseLegsRunGluedIsABendThatEndsTheTrunk) {
  const DrawnCharacter c = draw_character(animal_anatomy("deer", 15), 800);
  cv::Mat mask;
  cv::extractChannel(c.image, mask, 3);
  const Skeleton s = skeleton_from_mask(mask > 127);
  const BodyPlan plan = body_plan(s);
  auto near = [&](int n, const Eigen::Vector2d& p) {
    return n >= 0 &&
           (Eigen::Vector2d(s.nodes[static_cast<size_t>(n)].x, s.nodes[static_cast<size_t>(n)].y) - p).norm() <
               0.08 * std::max(c.image.cols, c.image.rows);
  };
  EXPECT_GT(plan.down.y(), 0) << "upside down";
  EXPECT_TRUE(near(plan.head_tip, c.head_tip));
  for (const auto& hoof : c.hind_hooves)
    EXPECT_TRUE(std::any_of(plan.hind_feet.begin(), plan.hind_feet.end(), [&](int f) { return near(f, hoof); }));
  for (const auto& hoof : c.front_hooves)
    EXPECT_TRUE(std::any_of(plan.front_feet.begin(), plan.front_feet.end(), [&](int f) { return near(f, hoof); }));
}
