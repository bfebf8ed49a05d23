#pragma once
#include "retarget2d/mesh/mesh.h"

#include <opencv2/core.hpp>

namespace retarget2d {

// The silhouette a mesh covers, rasterised: CV_8U, 255 inside a face, in the mesh's own pixel coordinates
// (pixel (x, y) covers [x, x+1) by [y, y+1)), just large enough to hold it. Throws InputError when the
// mesh has coordinates below zero or over 16384 (it is not in image pixels).
cv::Mat mesh_mask(const Mesh& mesh);

// What fraction of each pixel of mesh_mask's raster the faces cover, times 255 (CV_8U): the faces drawn
// at up to 4 times the resolution (the finer raster at most 4096 pixels a side) and averaged, as a
// drawing's antialiased alpha is (a face takes the fine pixels its edges pass through, so an edge reads up
// to a quarter pixel further out; mesh_mask takes whole pixels so). Throws as mesh_mask.
cv::Mat mesh_coverage(const Mesh& mesh);

// `mask` with slits up to `width` pixels wide closed, where closing them encloses no new hole: a mesh whose
// near legs are cut free of the body along their outline rasterises with such slits, and the medial axis
// would go round them; a tail that nearly touches a leg keeps its gap.
//   mask  CV_8U, nonzero inside
cv::Mat close_slits(const cv::Mat& mask, int width);

} // namespace retarget2d
