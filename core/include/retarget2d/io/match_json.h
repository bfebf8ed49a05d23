#pragma once
#include "retarget2d/matching/match_skeletons.h"

#include <string>
#include <utility>
#include <vector>

namespace retarget2d {

// `retarget2d.match/1` text (see the interface): both skeletons, the matcher and its weights, the pairs
// (reference, target, step1, step2, score, and here also confidence), and as additions `followers`
// (unmatched target nodes and the node each follows), `confidence`, `measure_c` and each side's `body`
// (trunk ends, ground direction, the plan's confidence).
std::string match_to_json(const Skeleton& reference, const Skeleton& target, const SkeletonMatch& match,
                          const MatchOptions& options);

// Writes match_to_json atomically.
void write_match(const Skeleton& reference, const Skeleton& target, const SkeletonMatch& match,
                 const MatchOptions& options, const std::string& path);

// Correspondences given by hand, `retarget2d.pairs/1`: {"pairs": [{"reference": ID, "target": ID}, ...]}
// with node ids, or {"reference": [x, y], "target": [x, y]} with image points (the nearest node is taken).
// Throws InputError naming the file.
std::vector<std::pair<int, int>> read_pairs(const std::string& path, const Skeleton& reference, const Skeleton& target);

} // namespace retarget2d
