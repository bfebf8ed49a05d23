#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/motion/deformation_gradients.h"
#include "retarget2d/motion/hinged_parts.h"
#include "retarget2d/motion/motion_distance.h"
#include "retarget2d/motion/part_borders.h"
#include "retarget2d/motion/part_motions.h"
#include "retarget2d/motion/rigid_parts.h"
#include "motion/strip.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

using namespace retarget2d;

TEST(DeformationGradients, AnAffineMapIsEveryFacesGradient) {
  Sequence s = test::strip();
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V0, F);
  Eigen::Matrix2d A;
  A << 1.3, -0.4, 0.25, 0.8;
  const Eigen::MatrixX2d V = (V0 * A.transpose()).rowwise() + Eigen::RowVector2d(5, -7);
  const Eigen::MatrixX4d G = deformation_gradients(edge_matrix_inverses(V0, F), F, V);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    EXPECT_NEAR(G(f, 0), A(0, 0), 1e-12);
    EXPECT_NEAR(G(f, 1), A(0, 1), 1e-12);
    EXPECT_NEAR(G(f, 2), A(1, 0), 1e-12);
    EXPECT_NEAR(G(f, 3), A(1, 1), 1e-12);
  }
}

TEST(MotionDistance, AHingeIsWhereTheDistanceIs) {
  Sequence s = test::strip();
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V0, F);
  for (int t = 0; t < 12; ++t) s.frames.push_back(test::bent(V0, 0.6 * std::sin(t * M_PI / 6)));
  const MotionDistance d = motion_distance(s);
  double hinge = 0, rest = 0;
  for (Eigen::Index i = 0; i < d.D.size(); ++i) {
    const double x = (V0(d.edges.ends(i, 0), 0) + V0(d.edges.ends(i, 1), 0)) / 2;
    (std::abs(x - 50) < 3 ? hinge : rest) = std::max(std::abs(x - 50) < 3 ? hinge : rest, d.D(i));
  }
  EXPECT_GT(hinge, 0.01);
  EXPECT_LT(rest, 1e-20) << "rigid halves have identical gradients";

  // Two rigid halves (and the column of faces at the hinge, which bends: a band of its own), joints only at
  // the hinge, turning as far as the motion does.
  const Eigen::VectorXi parts = rigid_parts(signed_areas(V0, F).cwiseAbs(), d.edges, d.D);
  EXPECT_GE(parts.maxCoeff() + 1, 2);
  EXPECT_LE(parts.maxCoeff() + 1, 4);
  const auto members = part_vertices(F, parts, V0.rows());
  std::vector<std::vector<Rigid2>> motions;
  for (const auto& frame : s.frames) motions.push_back(part_motions(V0, members, frame));
  const auto borders = part_borders(s.base, d.edges, parts, motions);
  ASSERT_FALSE(borders.empty());
  for (const auto& b : borders) {
    EXPECT_TRUE(b.joint);
    EXPECT_NEAR(b.point.x(), 50, 2.5);
    EXPECT_NEAR(b.point.y(), 10, 1.5);
    EXPECT_GT(b.thickness, 5);
    EXPECT_GT(b.turn, 0.25 * 180 / M_PI);
  }
}

TEST(MotionDistance, FramesTheMeshCannotFollowAreLeftOut) {
  Sequence s = test::strip();
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V0, F);
  s.frames = {test::bent(V0, 0.3), test::bent(V0, -0.3), V0};
  s.frames[2].col(0) = 100 - s.frames[2].col(0).array(); // mirrored: every face flipped
  const MotionDistance d = motion_distance(s);
  EXPECT_TRUE(d.frame_used[0]);
  EXPECT_TRUE(d.frame_used[1]);
  EXPECT_FALSE(d.frame_used[2]);
  EXPECT_NEAR(d.folded(2), 1.0, 1e-12);
}

TEST(PartMotions, KabschRecoversARigidMotion) {
  Sequence s = test::strip();
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V0, F);
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const Eigen::MatrixX2d V = (V0 * R.transpose()).rowwise() + Eigen::RowVector2d(3, 4);
  const auto m = part_motions(V0, part_vertices(F, Eigen::VectorXi::Zero(F.rows()), V0.rows()), V);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_LT((m[0].R - R).norm(), 1e-12);
  EXPECT_LT((m[0].t - Eigen::Vector2d(3, 4)).norm(), 1e-9);
}

// A part that region merging left whole although it bends (the strip turning 8 degrees either way, blended
// over a third of its length): cut once, across the bone, at the hinge; a rigidly moving strip is not cut,
// nor one without a junction.
TEST(HingedParts, APartThatBendsIsCutAtItsHinge) {
  Sequence s = test::strip();
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V0, F);
  Skeleton skeleton; // a junction at the strip's left end (only a part holding one is tried), a bone along it
  skeleton.nodes = {{0, 1, 10, 'A', 10}, {1, 99, 10, 'E', 10}};
  skeleton.bones.push_back({0, 0, 1, Eigen::MatrixX2d(99, 2), Eigen::VectorXd::Constant(99, 10)});
  for (int k = 0; k < 99; ++k) skeleton.bones[0].path.row(k) << 1 + k, 10;
  auto blended = [&](double angle) {
    Eigen::MatrixX2d out = V0;
    for (Eigen::Index v = 0; v < V0.rows(); ++v) {
      const double w = std::clamp((V0(v, 0) - 35) / 30, 0.0, 1.0);
      const Eigen::Vector2d d = V0.row(v).transpose() - Eigen::Vector2d(50, 10);
      out.row(v) = (Eigen::Vector2d(50, 10) + Eigen::Rotation2Dd(w * angle) * d).transpose();
    }
    return out;
  };
  std::vector<Eigen::MatrixX2d> frames;
  for (int t = 0; t < 8; ++t) frames.push_back(blended(0.14 * std::sin(t * M_PI / 4)));
  const std::vector<bool> used(frames.size(), true);
  const Eigen::VectorXi whole = Eigen::VectorXi::Zero(F.rows());
  const Eigen::VectorXi cut = hinged_parts(V0, F, whole, frames, used, skeleton);
  ASSERT_EQ(cut.maxCoeff(), 1);
  // Every face left of x = 40 on one side and right of x = 60 on the other.
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const double x = (V0(F(f, 0), 0) + V0(F(f, 1), 0) + V0(F(f, 2), 0)) / 3;
    if (x < 40) {
      EXPECT_EQ(cut(f), cut(0));
    }
    if (x > 60) {
      EXPECT_NE(cut(f), cut(0));
    }
  }

  std::vector<Eigen::MatrixX2d> rigid;
  for (int t = 0; t < 8; ++t)
    rigid.push_back((V0 * Eigen::Rotation2Dd(0.2 * t).toRotationMatrix().transpose()).rowwise() +
                    Eigen::RowVector2d(t, 0));
  EXPECT_EQ(hinged_parts(V0, F, whole, rigid, used, skeleton).maxCoeff(), 0);
  skeleton.nodes[0].label = 'E';
  EXPECT_EQ(hinged_parts(V0, F, whole, frames, used, skeleton).maxCoeff(), 0);
}
