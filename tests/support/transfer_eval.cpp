#include "support/transfer_eval.h"

#include "retarget2d/matching/skeleton_graph.h"
#include "retarget2d/mesh/face_locator.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace retarget2d::test {

Sequence sequence_of(const Motion& motion) {
  Sequence s;
  s.base = motion.mesh;
  s.frames = motion.frames;
  for (size_t t = 0; t < motion.frames.size(); ++t) s.frame_files.push_back("frame_" + std::to_string(t + 1) + ".obj");
  return s;
}

std::vector<Eigen::MatrixX2d> carried_truth(const Eigen::MatrixX2d& V0, const Sequence& truth) {
  Eigen::MatrixX2d TV;
  Eigen::MatrixX3i TF;
  mesh_to_matrices(truth.base, TV, TF);
  const FaceLocator locator(TV, TF);
  std::vector<FaceLocator::Hit> hits;
  for (Eigen::Index v = 0; v < V0.rows(); ++v) hits.push_back(locator.locate(V0.row(v).transpose()));
  std::vector<Eigen::MatrixX2d> out;
  for (const auto& frame : truth.frames) {
    Eigen::MatrixX2d P(V0.rows(), 2);
    for (Eigen::Index v = 0; v < V0.rows(); ++v) {
      const auto& h = hits[static_cast<size_t>(v)];
      P.row(v).setZero();
      for (int k = 0; k < 3; ++k) P.row(v) += h.bary(k) * frame.row(TF(h.face, k));
    }
    out.push_back(P);
  }
  return out;
}

double silhouette_iou(const Eigen::MatrixX2d& Va, const Eigen::MatrixX3i& Fa, const Eigen::MatrixX2d& Vb,
                      const Eigen::MatrixX3i& Fb) {
  const Eigen::Vector2d lo =
      Va.colwise().minCoeff().transpose().cwiseMin(Vb.colwise().minCoeff().transpose()).array() - 2;
  const Eigen::Vector2d hi =
      Va.colwise().maxCoeff().transpose().cwiseMax(Vb.colwise().maxCoeff().transpose()).array() + 2;
  const cv::Size size(static_cast<int>(hi.x() - lo.x()) + 1, static_cast<int>(hi.y() - lo.y()) + 1);
  const auto raster = [&](const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F) {
    cv::Mat m = cv::Mat::zeros(size, CV_8U);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      cv::Point p[3];
      for (int k = 0; k < 3; ++k)
        p[k] = cv::Point(static_cast<int>(std::lround((V(F(f, k), 0) - lo.x()) * 4)),
                         static_cast<int>(std::lround((V(F(f, k), 1) - lo.y()) * 4)));
      cv::fillConvexPoly(m, p, 3, cv::Scalar(255), cv::LINE_8, 2); // vertices to a quarter pixel
    }
    return m;
  };
  const cv::Mat a = raster(Va, Fa), b = raster(Vb, Fb);
  cv::Mat both, either;
  cv::bitwise_and(a, b, both);
  cv::bitwise_or(a, b, either);
  const double u = cv::countNonZero(either);
  return u > 0 ? cv::countNonZero(both) / u : 1.0;
}

namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
  }
  return aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0;
}

} // namespace

TransferScore score_transfer(const Retargeter& rt, const Sequence* truth) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(rt.target(), V0, F);
  Eigen::MatrixX2d GV;
  Eigen::MatrixX3i GF;
  std::vector<Eigen::MatrixX2d> carried;
  if (truth) {
    mesh_to_matrices(truth->base, GV, GF);
    carried = carried_truth(V0, *truth);
  }
  const double height = V0.col(1).maxCoeff() - V0.col(1).minCoeff();
  TransferScore s;
  s.frames = rt.frames();
  if (truth && static_cast<int>(truth->frames.size()) != s.frames)
    throw std::invalid_argument("score_transfer: the truth has another number of frames");
  // Feet: matched pairs of foot tips, followed by the reference's tracks and the target's nearest vertex.
  const Skeleton& R = rt.joints().corrected.skeleton;
  const Skeleton& T = rt.target_skeleton();
  const SkeletonGraph gr(R), gt(T);
  std::vector<std::pair<int, int>> feet; // (reference node index, target vertex)
  const BodyPlan& tp = rt.match().target_plan;
  for (const auto& p : rt.match().pairs) {
    if (p.shared) continue; // the transfer moves each target foot with its unshared partner
    const int t = gt.index.at(p.target);
    bool foot = false;
    for (const int f : tp.front_feet) foot |= f == t;
    for (const int f : tp.hind_feet) foot |= f == t;
    if (!foot) continue;
    Eigen::Index v = 0;
    (V0.rowwise() - Eigen::RowVector2d(T.nodes[static_cast<size_t>(t)].x, T.nodes[static_cast<size_t>(t)].y))
        .rowwise()
        .squaredNorm()
        .minCoeff(&v);
    feet.emplace_back(gr.index.at(p.reference), static_cast<int>(v));
  }
  std::vector<std::vector<double>> ref_x(feet.size()), tgt_x(feet.size());
  for (int t = 0; t < s.frames; ++t) {
    const RetargetFrame f = rt.frame(t);
    s.flipped += f.flipped;
    if (truth) {
      s.error += (f.V - carried[static_cast<size_t>(t)]).rowwise().norm().mean() / height / s.frames;
      s.iou += silhouette_iou(f.V, F, truth->frames[static_cast<size_t>(t)], GF) / s.frames;
      s.static_iou += silhouette_iou(V0, F, truth->frames[static_cast<size_t>(t)], GF) / s.frames;
      for (const auto& foot : feet)
        s.feet_error += (f.V.row(foot.second) - carried[static_cast<size_t>(t)].row(foot.second)).norm() / height /
                        static_cast<double>(s.frames * feet.size());
    }
    // Horizontal position relative to the body's mean (a gallop in place or moving alike).
    const double ref_mid = rt.reference().frames[static_cast<size_t>(t)].col(0).mean(), tgt_mid = f.V.col(0).mean();
    for (size_t k = 0; k < feet.size(); ++k) {
      ref_x[k].push_back(rt.joints().tracks[static_cast<size_t>(t)](feet[k].first, 0) - ref_mid);
      tgt_x[k].push_back(f.V(feet[k].second, 0) - tgt_mid);
    }
  }
  const bool ref_right = rt.match().reference_plan.front.x() > rt.match().reference_plan.hind.x();
  const bool tgt_right = rt.match().target_plan.front.x() > rt.match().target_plan.hind.x();
  const double mirror = ref_right == tgt_right ? 1.0 : -1.0;
  Eigen::MatrixX2d RV;
  Eigen::MatrixX3i RF;
  mesh_to_matrices(rt.reference().base, RV, RF);
  const double ref_height = RV.col(1).maxCoeff() - RV.col(1).minCoeff();
  const auto range = [](const std::vector<double>& x) {
    return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
  };
  for (size_t k = 0; k < feet.size(); ++k) {
    s.feet_phase += mirror * correlation(ref_x[k], tgt_x[k]) / static_cast<double>(feet.size());
    s.feet_swing +=
        range(tgt_x[k]) / height / std::max(range(ref_x[k]) / ref_height, 1e-9) / static_cast<double>(feet.size());
  }
  s.feet = static_cast<int>(feet.size());
  return s;
}

} // namespace retarget2d::test
