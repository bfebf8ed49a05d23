#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace retarget2d {

// How the cross-bone scale beta is chosen (method 3.1, the paper's three choices).
struct Beta {
  enum Kind { One, Alpha, Number } kind = One;
  double value = 1; // for Number
};

// Beta from its spelling on the command line and in Python: "one", "alpha" or a positive number. Throws
// InputError naming `option` (e.g. "--beta") otherwise.
Beta beta_from_string(const std::string& text, const std::string& option = "beta");

// The change of every bone from the base pose to one frame (method eqs. 9 to 13), as a 2 by 2 matrix in the
// bone's own frame: scale along the bone by alpha (its length ratio) and across it by beta, then rotate by
// theta (the turn of its direction): M = R(theta) U diag(alpha, beta) U^T, U = [u n] the base direction and
// its normal. Also theta (radians) and alpha per bone.
//   base   #N by 2 node positions in the base pose
//   frame  #N by 2 node positions in the frame
//   bones  #B by 2 node indices (from, to)
struct BoneChange {
  Eigen::Matrix2d M = Eigen::Matrix2d::Identity();
  double theta = 0, alpha = 1;
};
std::vector<BoneChange> bone_changes(const Eigen::MatrixX2d& base, const Eigen::MatrixX2d& frame,
                                     const Eigen::MatrixX2i& bones, const Beta& beta = {});

// The scale across a bone that `beta` asks for, given the bone's length ratio alpha.
double across_scale(const Beta& beta, double alpha);

// M = R(theta) U diag(alpha, across) U^T, U = [u n] with u the unit `direction` of the bone in its base pose
// and n its normal: the change of one bone in its own frame.
Eigen::Matrix2d bone_matrix(double theta, double alpha, double across, const Eigen::Vector2d& direction);

} // namespace retarget2d
