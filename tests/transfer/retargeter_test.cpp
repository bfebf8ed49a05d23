#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/matching/skeleton_graph.h"
#include "retarget2d/motion/deformation_gradients.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/transfer/retargeter.h"
#include "retarget2d/transfer/target_from_image.h"
#include "support/test_support.h"
#include "support/transfer_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
// follows the reference frames within 1 % of the height (the goal). Measured (transfer_table):
// 0.55 to 0.93 % on the eight motions (the horse's and the panther's gallops 1.05 and 1.08 % before the
// flank cuts and the limb nodes paired between their neighbours' pairs). Carrying the reference's own
// gradients is what brought the walks and the cat under it first.
TEST(Retargeter, SelfTransferFollowsTheReferenceFrames) {
  for (const char* animal : {"horse", "panther", "camel", "cat"})
    for (const char* gait : {"walk", "gallop"}) {
      const Pair p = pair(animal, animal, gait);
      const Retargeter rt = retargeter(p);
      const Sequence truth = test::sequence_of(p.truth);
      const test::TransferScore s = test::score_transfer(rt, &truth);
      RetargetOptions bones_only;
      bones_only.carry_gradients = 0;
      const test::TransferScore b = test::score_transfer(retargeter(p, bones_only), &truth);
      std::printf("  %s %s onto itself: error %.2f %% of the height (%.2f %% by the bones' rotations alone), IoU "
                  "%.3f (standing still %.3f), %d flipped\n",
                  animal, gait, 100 * s.error, 100 * b.error, s.iou, s.static_iou, s.flipped);
      EXPECT_EQ(s.flipped, 0);
      EXPECT_LT(s.error, 0.01) << animal << " " << gait;
      EXPECT_LT(s.error, b.error) << animal << " " << gait;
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

// Thighs and upper arms inside the body outline swing with their legs: where a leg leaves the trunk and the
// truth's triangles turn away from the trunk, ours turn closer to them than the trunk does. Measured: 22.0
// against 26.2 degrees on the camel (the near and far legs' tops share those triangles in a single-layer
// drawing, and the truth turns them opposite ways; carry_parts gives 21.8).
TEST(Retargeter, LegTopsInsideTheBodySwingWithTheirLegs) {
  const Pair p = pair("horse", "camel", "gallop");
  const Retargeter rt = retargeter(p);
  const Skeleton& T = rt.target_skeleton();
  const BodyPlan& plan = rt.match().target_plan;
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(rt.target(), V0, F);
  const Eigen::MatrixX4d inverses = edge_matrix_inverses(V0, F);
  const auto turn = [](const Eigen::MatrixX4d& D, Eigen::Index f) {
    return std::atan2(D(f, 2) - D(f, 1), D(f, 0) + D(f, 3));
  };
  // Leg tops: below each trunk end (a hip, a withers), between a third and the whole of its half-thickness
  // down, within a third aside; the trunk: around the trunk's middle.
  std::vector<Eigen::Index> tops, middle;
  const Eigen::Vector2d mid = 0.5 * (plan.hind + plan.front);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d c = (V0.row(F(f, 0)) + V0.row(F(f, 1)) + V0.row(F(f, 2))).transpose() / 3.0;
    for (const int n : {plan.trunk.front(), plan.trunk.back()}) {
      const auto& node = T.nodes[static_cast<size_t>(n)];
      const Eigen::Vector2d d = c - Eigen::Vector2d(node.x, node.y);
      const double down = d.dot(plan.down), aside = (d - down * plan.down).norm();
      if (down > 0.3 * node.radius && down < node.radius && aside < 0.3 * node.radius) tops.push_back(f);
    }
    if ((c - mid).norm() < 0.3 * T.nodes[static_cast<size_t>(plan.trunk.front())].radius) middle.push_back(f);
  }
  ASSERT_GT(tops.size(), 10u);
  ASSERT_GT(middle.size(), 3u);
  const std::vector<Eigen::MatrixX2d> truth = test::carried_truth(V0, test::sequence_of(p.truth));
  // Only where the truth's leg top does swing away from the trunk (by 8 degrees or more): over the hip the
  // single-layer drawing is partly body, partly thigh.
  double ours = 0, trunk = 0;
  int n = 0;
  for (int t = 0; t < rt.frames(); ++t) {
    const Eigen::MatrixX4d D = deformation_gradients(inverses, F, rt.frame(t).V);
    const Eigen::MatrixX4d G = deformation_gradients(inverses, F, truth[static_cast<size_t>(t)]);
    double body = 0;
    for (const Eigen::Index f : middle) body += turn(G, f) / static_cast<double>(middle.size());
    for (const Eigen::Index f : tops) {
      const double off = std::abs(std::remainder(body - turn(G, f), 2 * M_PI));
      if (off < 8 * M_PI / 180) continue;
      ours += std::abs(std::remainder(turn(D, f) - turn(G, f), 2 * M_PI)), trunk += off, ++n;
    }
  }
  ASSERT_GT(n, 100);
  std::printf("  camel leg tops swinging in the truth (%d triangle-frames): turn error %.1f degrees against the "
              "trunk's %.1f\n",
              n, ours / n * 180 / M_PI, trunk / n * 180 / M_PI);
  EXPECT_LT(ours, 0.9 * trunk);
}

// The viewer's sliders: new weights re-match (a new factor only where the held vertices change), a new beta is only a
// new right-hand side, and either gives what a retargeter built with them from the start gives.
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
  // A matcher it does not know is refused, and the match stays.
  EXPECT_THROW(rt.set_matcher("nearest"), InputError);
  EXPECT_EQ(rt.options().matcher, "default");
  EXPECT_LT((rt.frame(7).V - fresh.frame(7).V).cwiseAbs().maxCoeff(), 1e-6);
}

// Onto its own drawing, each target foot lands near where the reference's foot is, with the rotation copy
// (its nodes held where the chained skeleton puts them) and with foot placement. Measured 1.3 and 1.8 % of
// the height (before the nodes were held: 3.2 and 2.9 %, when foot placement was the closer); the rest is
// where the two skeletons put a foot's end node, which neither moves.
TEST(Retargeter, BothTransfersPutTheFeetWhereTheReferencesAre) {
  const Pair p = pair("horse", "horse", "walk");
  Retargeter rt = retargeter(p);
  const Skeleton& R = rt.joints().corrected.skeleton;
  const SkeletonGraph gr(R), gt(rt.transfer_skeleton());
  const BodyPlan& plan = rt.match().target_plan;
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(rt.target(), V0, F);
  const double height = V0.col(1).maxCoeff() - V0.col(1).minCoeff();
  // The target mesh's vertex at each matched foot, against the reference foot's track.
  std::vector<std::pair<Eigen::Index, int>> feet;
  for (const auto& pr : rt.match().pairs) {
    const int t = gt.index.at(pr.target);
    if (std::find(plan.front_feet.begin(), plan.front_feet.end(), t) == plan.front_feet.end() &&
        std::find(plan.hind_feet.begin(), plan.hind_feet.end(), t) == plan.hind_feet.end())
      continue;
    const auto& node = rt.transfer_skeleton().nodes[static_cast<size_t>(t)];
    Eigen::Index v = 0;
    (V0.rowwise() - Eigen::RowVector2d(node.x, node.y)).rowwise().squaredNorm().minCoeff(&v);
    feet.emplace_back(v, gr.index.at(pr.reference));
  }
  ASSERT_GE(feet.size(), 3u);
  const auto foot_error = [&] {
    double e = 0;
    for (int f = 0; f < rt.frames(); ++f) {
      const Eigen::MatrixX2d V = rt.frame(f).V;
      for (const auto& [v, r] : feet) e += (V.row(v) - rt.joints().tracks[static_cast<size_t>(f)].row(r)).norm();
    }
    return e / static_cast<double>(feet.size() * static_cast<size_t>(rt.frames())) / height;
  };
  const double rotations = foot_error();
  rt.set_transfer(Transfer::Feet);
  const double placed = foot_error();
  std::printf("  horse walk onto itself, feet from the reference's: rotations %.2f %%, feet %.2f %% of the height\n",
              100 * rotations, 100 * placed);
  EXPECT_LT(rotations, 0.02);
  EXPECT_LT(placed, 0.025);
}

// The measured alternative: triangles following the bones the reference's near-rigid parts give them. It
// moves some triangles to other bones and still folds none (it measures a little worse, so it is off).
TEST(Retargeter, CarryingTheReferencesPartsIsAnOption) {
  const Pair p = pair("horse", "deer", "gallop");
  RetargetOptions o;
  o.carry_parts = true;
  const Retargeter nearest = retargeter(p), carried = retargeter(p, o);
  const long moved = (nearest.face_bones().array() != carried.face_bones().array()).count();
  const Sequence truth = test::sequence_of(p.truth);
  const test::TransferScore a = test::score_transfer(nearest, &truth), b = test::score_transfer(carried, &truth);
  std::printf("  horse onto deer: %ld of %ld triangles follow another bone; error %.2f against %.2f %%\n", moved,
              static_cast<long>(carried.face_bones().size()), 100 * b.error, 100 * a.error);
  EXPECT_GT(moved, 10);
  EXPECT_EQ(b.flipped, 0);
  EXPECT_GT(b.iou, b.static_iou + 0.1);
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

// Real data: the 2D horse gallop (Sumner and Popovic's, in ../shared/data) onto Sumner's camel drawing and
// onto the GLID deer (one front and one hind leg drawn): the matched feet move in phase with the horse's
// and swing, no triangle is left turned over (the untangling turns back the ones crushed at the notches the
// legs swing into: 9 on the camel, 16 on the deer), and both videos play back whole.
TEST(Retargeter, RealGallopOntoTheCamelAndTheDeer) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const Sequence gallop = read_sequence(data + "/motion/sumner_gallop_2d/horse");
  const MotionJoints joints = motion_joints(gallop);
  for (const auto& [name, path] :
       {std::pair<std::string, std::string>{"camel", "/motion/sumner_gallop_2d/camel/image.png"},
        {"deer", "/characters/glid/deer/image.png"}}) {
    const TargetCharacter t = target_from_image(read_image(data + path), name);
    const Retargeter rt(gallop, t.mesh.mesh, t.skeleton, {}, &joints, t.stems);
    const test::TransferScore s = test::score_transfer(rt, nullptr);
    std::printf("  horse gallop onto the %s: %d frames, %d triangles turned over in all (of %zu a frame), feet %d "
                "in phase %.2f, swing %.2f\n",
                name.c_str(), s.frames, s.flipped, rt.target().n_faces(), s.feet, s.feet_phase, s.feet_swing);
    EXPECT_GE(s.feet, name == "camel" ? 4 : 2);
    EXPECT_GT(s.feet_phase, 0.9);
    EXPECT_GT(s.feet_swing, 0.5);
    EXPECT_EQ(s.flipped, 0);
    test::TempDir tmp;
    const auto r = test::run_cli("run --reference '" + data + "/motion/sumner_gallop_2d/horse' --target '" + data +
                                 path + "' -o " + tmp.file("out") + " --formats mp4");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(test::video_frame_count(tmp.file("out/animation.mp4")), static_cast<int>(gallop.frames.size()));
  }
}
