#include "retarget2d/error.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/transfer/retargeter.h"
#include "retarget2d/transfer/target_from_image.h"
#include "support/test_support.h"
#include "support/transfer_eval.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace retarget2d;

namespace {

struct Pair {
  Motion reference, truth;
  TargetCharacter target;
};

// The reference's motion, and the target drawn and posed by the generator with the same gait (its truth).
Pair pair(const std::string& reference, const std::string& target, const std::string& gait) {
  Pair p{make_motion(reference, gait), make_motion(target, gait), {}};
  p.target = target_from_image({p.truth.character.image, true}, target);
  return p;
}

Retargeter retargeter(const Pair& p, const RetargetOptions& options = {}) {
  return Retargeter(test::sequence_of(p.reference), p.target.mesh.mesh, p.target.skeleton, options, nullptr,
                    p.target.stems);
}

} // namespace

// The method's own check: the reference's motion onto its own drawing (meshed anew from the picture)
// follows the reference frames. Measured (transfer_table): 1.4 to 3.4 % of the height on the project's
// motions; the goal is 1 %, not met: the error sits in the legs, where the drawing's single-layer
// mesh carries what the reference's cut-free legs do not.
TEST(Retargeter, SelfTransferFollowsTheReferenceFrames) {
  for (const char* animal : {"horse", "cat"})
    for (const char* gait : {"walk", "gallop"}) {
      const Pair p = pair(animal, animal, gait);
      const Retargeter rt = retargeter(p);
      const Sequence truth = test::sequence_of(p.truth);
      const test::TransferScore s = test::score_transfer(rt, &truth);
      std::printf("  %s %s onto itself: error %.2f %% of the height, IoU %.3f (standing still %.3f), %d flipped\n",
                  animal, gait, 100 * s.error, s.iou, s.static_iou, s.flipped);
      EXPECT_EQ(s.flipped, 0);
      EXPECT_LT(s.error, 0.035) << animal << " " << gait;
      EXPECT_GT(s.iou, s.static_iou + 0.1) << animal << " " << gait;
      EXPECT_GT(s.feet_phase, 0.9);
    }
}

// The paper's six pairs: no triangle turns over, every matched foot moves in phase with its reference foot
// and the silhouette follows the target's own ground-truth gallop far better than standing still.
TEST(Retargeter, ThePapersSixPairsGallopWithoutFolding) {
  for (const auto& [reference, target] : paper_pairs()) {
    const Pair p = pair(reference, target, "gallop");
    const Retargeter rt = retargeter(p);
    const Sequence truth = test::sequence_of(p.truth);
    const test::TransferScore s = test::score_transfer(rt, &truth);
    std::printf("  %s onto %s: %d flipped, IoU %.3f (standing still %.3f), feet %d in phase %.2f, swing %.2f\n",
                reference.c_str(), target.c_str(), s.flipped, s.iou, s.static_iou, s.feet, s.feet_phase, s.feet_swing);
    EXPECT_EQ(s.flipped, 0) << target;
    EXPECT_GE(s.feet, 3) << target;
    EXPECT_GT(s.feet_phase, 0.9) << target;
    EXPECT_GT(s.feet_swing, 0.5) << target;
    EXPECT_GT(s.iou, s.static_iou + 0.1) << target;
  }
}

// Thighs and upper arms inside the body outline swing with their legs: the triangles just above where each
// leg leaves the body follow a leg bone, not the trunk.
TEST(Retargeter, LegTopsInsideTheBodyFollowTheirLegs) {
  const Pair p = pair("horse", "camel", "gallop");
  const Retargeter rt = retargeter(p);
  const Skeleton& T = rt.transfer_skeleton();
  const BodyPlan& plan = rt.match().target_plan;
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(rt.target(), V0, F);
  // Trunk bones: both ends on the trunk.
  std::vector<bool> on_trunk(T.nodes.size(), false);
  for (const int n : plan.trunk) on_trunk[static_cast<size_t>(n)] = true;
  std::map<int, size_t> index;
  for (size_t i = 0; i < T.nodes.size(); ++i) index[T.nodes[i].id] = i;
  int leg = 0, trunk = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d c = (V0.row(F(f, 0)) + V0.row(F(f, 1)) + V0.row(F(f, 2))).transpose() / 3.0;
    // Inside the body: between the trunk line and the belly, within a trunk thickness of a leg's top.
    bool near_top = false;
    for (const int n : plan.trunk) {
      const auto& node = T.nodes[static_cast<size_t>(n)];
      const Eigen::Vector2d q(node.x, node.y);
      const double along = (c - q).dot(plan.down);
      const double aside = (c - q - along * plan.down).norm();
      near_top |= along > 0.3 * node.radius && along < 0.9 * node.radius && aside < 0.3 * node.radius;
    }
    if (!near_top) continue;
    const Skeleton::Bone& b = T.bones[static_cast<size_t>(rt.face_bones()(f))];
    (on_trunk[index[b.from]] && on_trunk[index[b.to]] ? trunk : leg) += 1;
  }
  std::printf("  leg tops inside the camel's body: %d triangles follow a leg, %d the trunk\n", leg, trunk);
  EXPECT_GT(leg, 10);
  EXPECT_GT(leg, 2 * trunk);
}

// The viewer's sliders: new weights re-match without a new factor, a new beta is only a new right-hand
// side, and either gives what a retargeter built with them from the start gives.
TEST(Retargeter, NewWeightsAndBetaAgreeWithAFreshRetargeter) {
  const Pair p = pair("panther", "wolf", "walk");
  Retargeter rt = retargeter(p);
  RetargetOptions o;
  o.match.eta = 0.9, o.match.gamma = 0.1;
  o.beta = {Beta::Alpha, 1};
  const Retargeter fresh = retargeter(p, o);
  rt.set_weights(0.9, 0.1);
  rt.set_beta({Beta::Alpha, 1});
  for (const int t : {0, 7, 15}) {
    const Eigen::MatrixX2d a = rt.frame(t).V, b = fresh.frame(t).V;
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6) << "frame " << t;
  }
  EXPECT_THROW(rt.frame(rt.frames()), std::out_of_range);
}

TEST(Retargeter, RefusesCharactersOfWildlyDifferentSizes) {
  const Pair p = pair("horse", "goat", "walk");
  Sequence scaled = test::sequence_of(p.reference);
  for (auto& f : scaled.frames) f *= 1000;
  Mesh base = scaled.base;
  for (const auto v : base.vertices()) base.set_point(v, base.point(v) * 1000);
  scaled.base = base;
  EXPECT_THROW(Retargeter(scaled, p.target.mesh.mesh, p.target.skeleton), InputError);
}
