#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <Eigen/Core>

namespace retarget2d {

// The bone each triangle of a mesh lies nearest to, measured inside the shape (paper Fig. 15, with the
// distance taken along the mesh's face graph from the bone's path, so a belly triangle does not follow a
// leg it is merely close to across empty space), and where along that bone it lies.
struct TriangleBones {
  Eigen::VectorXi bone;     // #F index into skeleton.bones (-1 on a face the skeleton cannot reach)
  Eigen::VectorXd along;    // #F arc length from the bone's `from` node to that point, pixels
  Eigen::VectorXd across;   // #F signed distance of the face's centroid from the path, in the path's
                            //    half-thicknesses (positive to the left of from -> to, in x right, y down)
  Eigen::VectorXd distance; // #F inside-the-shape distance from the bone, pixels
};

//   V  #V by 2 positions;  F  #F by 3 triangles;  skeleton  in the same coordinates
TriangleBones triangle_bones(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Skeleton& skeleton);

} // namespace retarget2d
