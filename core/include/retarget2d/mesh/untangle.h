#pragma once
#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// Local untangling of a deformed triangle mesh: where a joint bends further than the drawing's notch
// beside it allows (a leg swinging into the belly, a head nodding into the throat), the least-squares
// solve crushes a triangle there past flat. Each sweep steps every vertex of a turned-over triangle
// towards one of two goals, the mean of its neighbours or where its rest position lies on the best rigid
// fit of its neighbours' rest positions to their present ones, by whichever of 1, 3/4, 1/2, 1/4 and 1/8
// of the way leaves the fewest of its triangles turned over, and of those its worst triangle least
// crushed (or stays put); after two sweeps that leave some turned, their neighbours move too, to make
// room. A tangle the sweeps leave (stepping any one vertex turns another over) is laid out anew within
// one to four rings of it, its rim held (and first the outline's vertices in it too), each other vertex at
// the mean of its neighbours (Tutte), kept only where fewer triangles turn over. Vertices further away do
// not move.
//   V       #V by 2 deformed positions, changed in place
//   F       #F by 3 triangles (vertex indices)
//   V0      #V by 2 rest positions: the orientations to keep
//   sweeps  at most this many (0: only count; the new layout follows only sweeps)
// Returns the number of triangles still turned over (area of the other sign than at rest, or zero).
int untangle(Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& V0, int sweeps = 16);

// The same split for many frames of one mesh: what depends on the rest pose only (each vertex's faces,
// the rest areas), computed once. A new mesh or rest pose invalidates it.
struct UntangleData {
  Eigen::MatrixX3i F;
  Eigen::MatrixX2d V0;
  Eigen::VectorXd rest;                         // #F signed areas at rest
  std::vector<std::vector<Eigen::Index>> faces; // per vertex, the faces around it
  std::vector<bool> outline;                    // per vertex, whether it is on the mesh's boundary
};
void untangle_precompute(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& V0, UntangleData& data);
int untangle_solve(const UntangleData& data, Eigen::MatrixX2d& V, int sweeps = 16);

} // namespace retarget2d
