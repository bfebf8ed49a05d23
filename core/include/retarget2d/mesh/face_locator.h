#pragma once
#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Which triangle of a 2D mesh holds a point, through a uniform grid over the triangles' bounding boxes
// (cells about the mean edge long, so a lookup tests a handful of triangles).
class FaceLocator {
public:
  //   V  #V by 2 positions;  F  #F by 3 triangles
  FaceLocator(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F);

  struct Hit {
    int face = -1;
    Eigen::Vector3d bary = Eigen::Vector3d::Zero(); // barycentric coordinates of the point (or, outside the
                                                    // mesh, of the nearest point on the nearest triangle)
    double distance = 0;                            // 0 inside the mesh
  };
  // The triangle holding p; outside the mesh, the nearest one (searched ring by ring outwards).
  Hit locate(const Eigen::Vector2d& p) const;
  // Where a hit lies when the triangles move to positions V (#V by 2, the same vertices): the point a
  // triangle carries along.
  Eigen::Vector2d carried(const Hit& hit, const Eigen::MatrixX2d& V) const;

private:
  const Eigen::MatrixX2d V_;
  const Eigen::MatrixX3i F_;
  Eigen::Vector2d origin_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  Hit test(int face, const Eigen::Vector2d& p) const;
};

} // namespace retarget2d
