#include "retarget2d/skeleton/curve_evolution.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace retarget2d;

namespace {

// A square of side 100 sampled every unit, with a small zig-zag along each side.
Eigen::MatrixX2d noisy_square() {
  std::vector<Eigen::RowVector2d> pts;
  const Eigen::RowVector2d corner[4] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int s = 0; s < 4; ++s) {
    const Eigen::RowVector2d a = corner[s], b = corner[(s + 1) % 4], n(-(b - a).y() / 100, (b - a).x() / 100);
    for (int k = 0; k < 100; ++k) pts.push_back(a + (b - a) * (k / 100.0) + n * (k % 2 ? 0.4 : 0.0));
  }
  Eigen::MatrixX2d P(pts.size(), 2);
  for (size_t i = 0; i < pts.size(); ++i) P.row(i) = pts[i];
  return P;
}

} // namespace

TEST(CurveEvolution, KeepsTheCornersOfANoisySquare) {
  const Eigen::MatrixX2d P = noisy_square();
  const std::vector<int> kept = curve_evolution(P, 4);
  ASSERT_EQ(kept.size(), 4u);
  for (const int k : kept) EXPECT_EQ(k % 100, 0) << "kept sample " << k << ", not a corner";
  const std::vector<bool> convex = convex_corners(P, kept, true);
  for (const bool c : convex) EXPECT_TRUE(c);
}

TEST(CurveEvolution, StopsAtTheRelevanceBoundAndIgnoresScale) {
  const Eigen::MatrixX2d P = noisy_square();
  // Relevance is scale-free: an irregular star (no ties between vertices) ten times larger keeps the same
  // vertices.
  Eigen::MatrixX2d star(60, 2);
  for (int i = 0; i < 60; ++i) {
    const double t = 2 * M_PI * i / 60, r = 50 + 20 * std::sin(5 * t) + 3 * std::sin(17 * t + 1);
    star.row(i) << r * std::cos(t), r * std::sin(t);
  }
  EXPECT_EQ(curve_evolution(star, 10), curve_evolution(star * 10, 10));
  // With a bound above the zig-zag's relevance but below the corners', only the corners stay.
  const std::vector<int> kept = curve_evolution(P, 3, 0.01);
  EXPECT_EQ(kept.size(), 4u);
  EXPECT_THROW(curve_evolution(P, 2), std::invalid_argument);
}

TEST(CurveEvolution, TellsConcaveCornersFromConvexOnes) {
  // An L shape, counter-clockwise: one concave corner at (50, 50).
  Eigen::MatrixX2d L(6, 2);
  L << 0, 0, 100, 0, 100, 50, 50, 50, 50, 100, 0, 100;
  const std::vector<int> all{0, 1, 2, 3, 4, 5};
  const std::vector<bool> convex = convex_corners(L, all, true);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(convex[i], i != 3) << i;
}
