#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// Every length here is relative (to the shape's size or to its local half-thickness r), so a drawing
// gives nearly the same skeleton at any resolution.
struct SkeletonOptions {
  // Corners the outer contour keeps under discrete curve evolution; each convex one may end a branch.
  int corners = 32;
  // ... or fewer: evolution stops before removing a corner more relevant than this (0: never).
  double relevance = 0;
  // An end branch that, run out to the outline, reaches less than this many r past the inscribed circle
  // of the junction it leaves is a bump of the outline (a rump, a chest): pruned. Ears and short tails
  // reach further.
  double spur = 0.15;
  // End branches whose medial discs cover less of the shape that no other bone covers than this many
  // squared r of their junction are pruned, least first: the several corners of a round rump or chest,
  // each made redundant by the others. Ears, short tails and feet cover far more.
  double area = 0.03;
  // End branches shorter than this many r, out of a junction with only one other bone, whose ends see
  // each other across the shape, are the corners of one tip (a flat hoof, a paw): one branch replaces
  // them, to the middle of the tip's corners, or to the corner reaching clearly furthest past the
  // junction's disc (a paw's toe).
  double fork = 2.5;
  // Junctions joined by a straight line shorter than this many r (the smaller of the two) are one
  // junction found twice (method 2.2): merged at their mean. At 1 each lies inside the other's inscribed
  // disc; more would merge the hip and shoulder of a stubby body (a woolly camel, a cow) into one star.
  double merge = 1.0;
  // A bone turning by more than this (degrees) gets a connection node there: knees, hocks.
  double bend = 28;
  // A limb whose thickness profile changes slope by more than this (r per unit length) gets a connection
  // node there: the knee of a straight leg. 0 turns it off.
  double kink = 0.08;
  // An end chain's last bone (down to its end) longer than this many times its median r, past where it
  // leaves the body, gets a connection node at its best thickness breakpoint even when the kink is weak:
  // a limb drawn straight and even still has a knee. 0 turns it off.
  double limb = 6;
  // A bone above a connection node on an end chain (a thigh above a hock, an upper tail above its bend)
  // longer, end to end, than this many times its median r gets a connection node at its best thickness
  // breakpoint. 0 turns it off.
  double upper = 5;
  // The label circle: this many r around a node (method 2.1).
  double circle = 1.5;
  // Boundary samples: one every this fraction of the shape's size (longer side of its bounding box).
  double spacing = 0.0025;
  // The mask is resampled so the shape's longer side is this many pixels before anything else: the
  // same drawing at another resolution gives nearly the same skeleton, and huge drawings cost no more.
  double resolution = 768;
};

// The pruned skeleton of a silhouette (method 1.3): holes that touching limbs close cut open where their
// ends meet, the outline's Voronoi medial axis pruned by discrete curve evolution (Bai, Latecki and Liu
// 2007), cleaned of bumps and duplicate junctions, end branches
// run out to the outline, connection nodes where a branch bends, nodes labelled by the circle test.
// Node radius and bone radius carry the local half-thickness.
//   mask  CV_8U, 255 on the character and 0 off it (one component, as foreground_mask makes); values
//         between are the partial coverage of outline pixels (ForegroundMask::coverage, an antialiased
//         alpha), which places the outline to a fraction of a pixel. A mask that never reaches 255 counts
//         every nonzero pixel as inside.
// Throws InputError when the shape is too thin or small to have a skeleton.
Skeleton skeleton_from_mask(const cv::Mat& mask, const SkeletonOptions& options = {});

} // namespace retarget2d
