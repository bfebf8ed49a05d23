#pragma once
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/skeleton/skeleton.h"

#include <opencv2/core.hpp>

#include <vector>

namespace retarget2d {

// Where a drawing's two front (or two hind) legs overlap, its silhouette joins them: the skeleton has one
// stem from the trunk down to where they part, and a single-layer mesh glues them there, so legs swinging
// apart must fold it. The cut-out puppet's answer: a slit between them, from the notch where they part up
// the stem to within the trunk node's radius of it, so each leg hangs from the body by its own top.
struct LegStem {
  int top = 0, part = 0;    // node ids: the trunk node the stem leaves, the node where the legs part
  int leg_a = 0, leg_b = 0; // node ids: the first node below `part` on each leg
};
struct LegSlits {
  cv::Mat mask;               // CV_8U, 255 on every cut (2 to 6 pixels wide by the legs' thickness)
  std::vector<LegStem> stems; // one per slit between two legs
  cv::Mat flanks;             // CV_8U, 255 on the flank cuts alone (a part of `mask`)
};
// With the drawing, the slit follows its strokes (the near leg's outline) rather than the stem's middle,
// and with `flanks`, a near leg drawn over the body is cut free of it along its outline stroke, from the
// body's outline a quarter of the way up through the body (flank cuts; none where the drawing has no
// outline strokes).
//   mask      CV_8U, nonzero on the character
//   skeleton  of that mask;  plan  its body_plan
//   picture   BGRA drawing the mask is of (empty: cut along the stem, and no flank cuts)
LegSlits leg_slits(const cv::Mat& mask, const Skeleton& skeleton, const BodyPlan& plan, const cv::Mat& picture = {},
                   bool flanks = true);

// The skeleton with each slit stem doubled, so each leg has its own bones up to the trunk: leg b's copy of
// the stem (new nodes, ids after the largest) and the original for leg a, each moved half a thickness
// towards its own leg (none at the trunk, in full where the legs part), since the slit runs between them.
Skeleton split_stems(const Skeleton& skeleton, const std::vector<LegStem>& stems);

} // namespace retarget2d
