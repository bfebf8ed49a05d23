#include "retarget2d/transfer/bone_changes.h"

#include "retarget2d/error.h"

#include <cmath>
#include <cstdlib>

namespace retarget2d {

Beta beta_from_string(const std::string& s, const std::string& option) {
  if (s == "one") return {};
  if (s == "alpha") return {Beta::Alpha, 1};
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw InputError(option + " " + s + ": must be one, alpha or a positive number");
  return {Beta::Number, v};
}

std::vector<BoneChange> bone_changes(const Eigen::MatrixX2d& base, const Eigen::MatrixX2d& frame,
                                     const Eigen::MatrixX2i& bones, const Beta& beta) {
  std::vector<BoneChange> out(static_cast<size_t>(bones.rows()));
  for (Eigen::Index b = 0; b < bones.rows(); ++b) {
    const Eigen::Vector2d d0 = (base.row(bones(b, 1)) - base.row(bones(b, 0))).transpose();
    const Eigen::Vector2d d1 = (frame.row(bones(b, 1)) - frame.row(bones(b, 0))).transpose();
    BoneChange& c = out[static_cast<size_t>(b)];
    if (d0.norm() <= 0) continue; // a bone of no length keeps the identity
    c.alpha = d1.norm() / d0.norm();
    c.theta = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
    c.M = bone_matrix(c.theta, c.alpha, across_scale(beta, c.alpha), d0);
  }
  return out;
}

double across_scale(const Beta& beta, double alpha) {
  return beta.kind == Beta::One ? 1.0 : beta.kind == Beta::Alpha ? alpha : beta.value;
}

Eigen::Matrix2d bone_matrix(double theta, double alpha, double across, const Eigen::Vector2d& direction) {
  Eigen::Matrix2d U = Eigen::Matrix2d::Identity();
  if (direction.norm() > 0) {
    U.col(0) = direction.normalized();
    U.col(1) = Eigen::Vector2d(-U(1, 0), U(0, 0));
  }
  Eigen::Matrix2d R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R * U * Eigen::Vector2d(alpha, across).asDiagonal() * U.transpose();
}

} // namespace retarget2d
