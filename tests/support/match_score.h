#pragma once
#include "retarget2d/matching/match_skeletons.h"
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

// Matching scored as ../shared/tools/match_accuracy.py scores it, shared by the matching tests and the
// accuracy table (README).
namespace retarget2d::test {

struct Landmarks {
  std::vector<std::pair<std::string, Eigen::Vector2d>> items; // (kind, point): head, tail, front, hind
};

// One side of a pair: a drawing's skeleton, its landmarks and its size.
struct Side {
  Skeleton skeleton;
  Landmarks marks;
  double size = 1;
  cv::Mat picture; // BGRA
  cv::Mat mask;    // CV_8U, the skeleton's
};

// The skeleton of `mask` (CV_8U, as skeleton_from_mask reads it: a drawing's coverage) with its landmarks.
Side side_of(const cv::Mat& mask, const Landmarks& marks, const cv::Mat& picture);

// The file of a public drawing named by its key in ../shared/data/landmarks/landmarks.json
// (glid/deer/image.png, mpeg7/dog-3.gif, sumner2d/horse/base.png: the rest pose's picture, image.png).
std::string public_drawing(const std::string& data, const std::string& key);

// Every drawing of the landmarks file by its key: its skeleton (of the drawing's coverage) and landmarks.
std::map<std::string, Side> public_sides(const std::string& data);

// The public pairs of ../shared/data/landmarks/pairs.json (reference key, target key), both in the
// landmarks file.
std::vector<std::pair<std::string, std::string>> public_pairs(const std::string& data);

// A point of a w by h image with the image mirrored (k = 0) or turned clockwise by k quarter turns.
Eigen::Vector2d transformed_point(const Eigen::Vector2d& p, int k, int w, int h);

// The side mirrored (k = 0) or turned clockwise by k quarter turns: mask and landmarks transformed, the
// skeleton found anew from the transformed mask.
Side transformed_side(const Side& s, int k);

// The side drawn `factor` times as large: mask and picture resampled (by area when shrinking), landmarks
// with them, the skeleton found anew.
Side scaled_side(const Side& s, double factor);

// One of the project's animals drawn 1000 pixels wide with `seed` (0: the canonical character), with its
// ground-truth tips as landmarks (a hidden tail left out).
Side drawn_side(const std::string& animal, unsigned seed = 0);

// (right, reachable) landmarks, as match_accuracy.py's score(): the reference node nearest each landmark,
// within 8 % of the reference's size, must be matched to a target node whose nearest target landmark is of
// the same kind and within 10 % of the target's size; a kind counts at most as often as both sides have it.
// `ranked`, when given, gets (the pair's confidence, right) for every landmark whose node is matched and
// whose kind the target's landmarks have.
// DEBUG=1 in the environment prints every landmark's verdict.
std::pair<int, int> score_match(const SkeletonMatch& m, const Side& ref, const Side& tgt,
                                std::vector<std::pair<double, bool>>* ranked = nullptr);

// Every side matched by the default matcher to its copy in `copies` (the same keys): landmarks right, of
// those reachable, and the keys of the sides short of all of theirs.
struct OntoCopies {
  int right = 0, reach = 0;
  std::string short_of; // " key key ..."
};
OntoCopies match_onto_copies(const std::map<std::string, Side>& sides, const std::map<std::string, Side>& copies);

// How a matcher's confidence ranks the landmarks' pairs (score_match's `ranked`): the chance that a right
// one's pair is more confident than a wrong one's (0.5: no better than chance, 1: every wrong one below
// every right one), and how many of the wrong ones lie below the median confidence.
struct ConfidenceRanking {
  double probability = 0;
  int landmarks = 0, wrong = 0, below_median = 0;
};
ConfidenceRanking rank_confidence(const std::vector<std::pair<double, bool>>& ranked);

} // namespace retarget2d::test
