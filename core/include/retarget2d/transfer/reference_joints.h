#pragma once
#include "retarget2d/matching/match_skeletons.h"
#include "retarget2d/skeleton/skeleton.h"
#include "retarget2d/transfer/leg_slits.h"

#include <vector>

namespace retarget2d {

// The target's skeleton with a connection node wherever the reference's motion found a joint that no target
// node stands for: a reference connection node on a motion joint, matched to no target node of its own, gets
// one at the same share of the way along the matched chain (between the target nodes matched to its nearest
// matched neighbours either way), unless a target node lies within two of the target's half-thicknesses of
// that point. Each reference bone's turn goes to one target bone; a joint the target lacks spread its turn
// over a longer bone (the horse's far hock, found by its gallop, over the target's whole lower leg).
//   reference  the corrected skeleton;  joint  per reference node, CorrectedSkeleton::joint
//   match      reference to target, as matched
//   stems      the target's slit stems: a leg's first node below the parting becomes a new node put there
Skeleton with_reference_joints(const Skeleton& target, const Skeleton& reference, const std::vector<int>& joint,
                               const SkeletonMatch& match, std::vector<LegStem>& stems);

} // namespace retarget2d
