#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>

namespace retarget2d {

// The least-squares solve that keeps a deformed target mesh whole (Sumner and Popovic 2004; method 3.3 and
// 4): vertex positions X whose per-triangle deformation gradients D_f(X) = [x2 - x1, x3 - x1] O_f^-1 best
// match given 2 by 2 matrices G_f, area-weighted, with soft positional constraints at fixed vertices:
//   min_X  sum_f area_f ||D_f(X) - G_f||_F^2 + w sum_c ||X_c - P_c||^2.
// The normal equations have one matrix for x and y, (K + w C^T C), which depends only on the mesh and the
// constraint set: it is factorised once (CHOLMOD) and every frame costs a right-hand side and two
// triangular solves for both coordinates at once.
//
// What invalidates the cached factor: a new target mesh (V0, F), a new set of constrained vertices or a new
// weights. Not a new frame: new gradients G or new constraint positions P are only a new right-hand side
// (so neither are new eta, gamma or beta, which change G).
struct DeformationSolver {
  // CHOLMOD's factor and the solve's workspaces, kept out of this header. Copies of a solver share them:
  // one solve at a time per factor.
  struct Factor;
  std::shared_ptr<Factor> factor;
  Eigen::MatrixX3i F;           // #F by 3 the mesh's faces
  Eigen::MatrixXd coefficients; // #F by 6 the rows of D_f's two columns in q1, q2, q3, times the area
  Eigen::VectorXi constrained;  // #C constrained vertex indices
  Eigen::VectorXd weight;       // #C their weights, times the mesh's area
  Eigen::Index vertices = 0, faces = 0;
};

// Builds and factorises the system for mesh (V0, F) with soft constraints at `constrained`.
//   V0           #V by 2 rest positions of the target mesh
//   F            #F by 3 vertex indices (no zero-area triangle)
//   constrained  #C vertex indices held by soft constraints (at least one: translation is otherwise free)
//   weight       w, relative to the mesh's area (w * total area per constraint)
// Throws std::invalid_argument when the system cannot be factorised (no constraint, a degenerate face).
void deformation_precompute(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& constrained,
                            double weight, DeformationSolver& solver);
// The same with one weight per constrained vertex (#C).
void deformation_precompute(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::VectorXi& constrained,
                            const Eigen::VectorXd& weights, DeformationSolver& solver);

// One frame: the positions for target gradients G and constraint positions P.
//   G  #F by 4 row-major 2 by 2 matrices (a, b, c, d for [a b; c d])
//   P  #C by 2 positions of the constrained vertices, in `constrained`'s order
// Returns #V by 2.
Eigen::MatrixX2d deformation_solve(const DeformationSolver& solver, const Eigen::MatrixX4d& G,
                                   const Eigen::MatrixX2d& P);

// The one-off form: precompute and solve in one call (the cached solver gives the same result).
Eigen::MatrixX2d deformation_transfer(const Eigen::MatrixX2d& V0, const Eigen::MatrixX3i& F, const Eigen::MatrixX4d& G,
                                      const Eigen::VectorXi& constrained, const Eigen::MatrixX2d& P, double weight);

} // namespace retarget2d
