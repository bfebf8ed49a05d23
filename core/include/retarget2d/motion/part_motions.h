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

// Sums over point pairs (x in the base pose, y in a frame) that the least-squares rigid motion x -> y
// (Kabsch, in 2D) needs. Additive: a subset's motion follows from the whole's sums less the rest's.
struct RigidSums {
  double n = 0, xx = 0, yy = 0;
  Eigen::Vector2d x = Eigen::Vector2d::Zero(), y = Eigen::Vector2d::Zero();
  Eigen::Matrix2d xy = Eigen::Matrix2d::Zero();
  void add(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    n += 1, xx += p.squaredNorm(), yy += q.squaredNorm(), x += p, y += q, xy += p * q.transpose();
  }
  RigidSums operator-(const RigidSums& o) const {
    return {n - o.n, xx - o.xx, yy - o.yy, x - o.x, y - o.y, xy - o.xy};
  }
  double angle() const;    // the best rotation's angle (0 for no points)
  Rigid2 motion() const;   // the best rigid motion
  double residual() const; // its squared residual, summed over the points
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
