#pragma once
#include "retarget2d/motion/part_borders.h"
#include "retarget2d/skeleton/skeleton.h"

#include <vector>

namespace retarget2d {

// A skeleton corrected by the motion's joints (method 1.2, paper Fig. 5).
struct CorrectedSkeleton {
  static constexpr int none = -1, bend = -2;
  Skeleton skeleton;
  // Per node (same order): the border it sits on; `bend` where the shape bends along a bone inside one part
  // (add_bending_connections); `none` where the motion found no joint.
  std::vector<int> joint;
};

// Moves each junction and connection node to the nearest joint within `reach` times its radius (ends stay:
// they are tips, not pivots; a junction leaves a joint nearer another junction to that one); then, where a
// bone passes within `reach` times the local radius of a joint no node took (half of that where the bone
// does not cross the joint: neither its border nor a border shorter than its thickness from one of its parts
// into a part that moves with the other, as where merged overlapped legs run from a thigh into its shank
// beside the stifle), adds a connection node there. Every other node is kept: motion
// finds only the joints that move (a gallop hardly bends the neck), so the extracted skeleton stands
// wherever it says nothing.
// Two joints on the borders of one part are one joint when that part is a thin band between them: no
// more than `band` times the border's thickness squared in area, and the joints within a thickness. A
// joint is read twice, too, where a seam (a border that is no joint) splits the region on one side of it:
// the rump against the trunk and against the strip of back the near thigh's seam cuts off it. A node takes
// such reads within half its reach together, at their mean weighted by turn (the hips of the panther's
// and the cat's gallops: 4.4 and 4.6 % of the height from their nearest read, 2.9 and 2.0 % from the mean).
//   borders  from part_borders; only those marked joint are used
//   areas    #parts area of each part in the base pose
CorrectedSkeleton corrected_skeleton(const Skeleton& skeleton, const std::vector<PartBorder>& borders,
                                     const Eigen::VectorXd& areas, double reach = 1.0, double band = 0.5);

// Removes each connection node no joint took that lies on a stretch of bone running inside one part
// (crossing no border) from a joint to a joint or a tip, where the motion says the shape is straight: it
// bends less than `still` degrees, or it reads a bend that a node beside it reads more strongly (another
// such node within `span` radii that bends more, or a joint within 1.5 radii). The motion turned that
// part against its neighbours and it stayed straight there, so the node stood on a kink of the outline (a
// long tail's, a stiff limb's "knee"), not a joint. A stretch that ends at a node no joint took keeps its
// nodes: the motion may just not have moved it (a gallop's neck).
//   borders  those corrected_skeleton used
//   bends    #nodes of corrected.skeleton, node_bends in degrees (NaN: unknown)
void drop_still_connections(CorrectedSkeleton& corrected, const std::vector<PartBorder>& borders,
                            const Eigen::VectorXd& bends, double still = 5.0, double span = 3.0);

} // namespace retarget2d
