#pragma once
#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

namespace retarget2d {

// A medial axis as a graph: Voronoi vertices of boundary samples inside the shape, each with the radius of
// its inscribed circle (the local half-thickness), joined by Voronoi edges.
struct MedialAxis {
  Eigen::MatrixX2d points;              // #M by 2
  Eigen::VectorXd radius;               // #M
  std::vector<std::array<int, 2>> edges;
};

// The Voronoi medial axis of boundary samples, pruned as Bai, Latecki and Liu (2007) prune: a Voronoi edge
// stays only where its two generating samples lie in different parts of the contour partition, so only
// branches that end at a partition corner survive; boundary noise inside one part leaves no branch.
//   S     #S by 2 boundary samples (every loop, densely)
//   part  #S the contour part of each sample
//   mask  CV_8U, nonzero inside the shape, in S's pixel coordinates
MedialAxis pruned_medial_axis(const Eigen::MatrixX2d& S, const std::vector<int>& part, const cv::Mat& mask);

} // namespace retarget2d
