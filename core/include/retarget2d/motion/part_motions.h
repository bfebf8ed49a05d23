#pragma once
#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// A rigid motion x -> R x + t of the plane (R a rotation).
struct Rigid2 {
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Vector2d operator()(const Eigen::Vector2d& x) const { return R * x + t; }
};

// The vertices of every part (a vertex on a border belongs to each part it touches).
//   F  #F by 3;  parts  #F part per face;  vertices  #V
std::vector<std::vector<int>> part_vertices(const Eigen::MatrixX3i& F, const Eigen::VectorXi& parts,
                                            Eigen::Index vertices);

// The least-squares rigid motion (Kabsch, in 2D) of every part from the base pose to one frame.
//   V0       #V by 2 base positions
//   members  part_vertices
//   frame    #V by 2 positions
std::vector<Rigid2> part_motions(const Eigen::MatrixX2d& V0, const std::vector<std::vector<int>>& members,
                                 const Eigen::MatrixX2d& frame);

} // namespace retarget2d
