#pragma once
#include "retarget2d/matching/match_skeletons.h"

namespace retarget2d {

// The paper's matcher as written (method 2.3 and 2.4), for teaching and comparison: both skeletons turned
// onto their principal axis (PCA of their points), the target tried in its four sign flips; per label
// group, A first, then the C and then the E nodes reached along the lines of matched nodes, each pair scored
// by step 1 (eqs. 3 to 6: the share of the reference node's leaving angles that agree within minD = 50
// degrees) and step 2 (eq. 7: differences of the normalised lengths of the bones to the sub-nodes), each
// ranked 5 to 1 among a node's candidates, w_total = eta * w1 + gamma * w2, the one-to-one choice by optimal
// assignment; the flip with the largest total is kept. Pairs given by hand are kept.
SkeletonMatch match_skeletons_paper(const Skeleton& reference, const Skeleton& target,
                                    const MatchOptions& options = {});

} // namespace retarget2d
