#include "retarget2d/motion/motion_distance.h"

#include "retarget2d/error.h"
#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/motion/deformation_gradients.h"

#include <algorithm>
#include <cmath>

namespace retarget2d {

FaceEdges face_edges(const Mesh& mesh) {
  std::vector<Eigen::Vector2d> centroid(mesh.n_faces());
  for (const auto fh : mesh.faces()) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto vh : fh.vertices()) c += Eigen::Vector2d(mesh.point(vh)[0], mesh.point(vh)[1]) / 3.0;
    centroid[fh.idx()] = c;
  }
  std::vector<int> rows;
  for (const auto eh : mesh.edges())
    if (!eh.is_boundary()) rows.push_back(eh.idx());
  FaceEdges out;
  const auto n = static_cast<Eigen::Index>(rows.size());
  out.faces.resize(n, 2), out.ends.resize(n, 2), out.geo.resize(n), out.length.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto h = mesh.halfedge_handle(mesh.edge_handle(static_cast<unsigned>(rows[static_cast<size_t>(k)])), 0);
    const auto o = mesh.opposite_halfedge_handle(h);
    const int f0 = mesh.face_handle(h).idx(), f1 = mesh.face_handle(o).idx();
    const auto from = mesh.from_vertex_handle(h), to = mesh.to_vertex_handle(h);
    const auto p = mesh.point(from), q = mesh.point(to);
    const Eigen::Vector2d a(p[0], p[1]), b(q[0], q[1]), mid = (a + b) / 2;
    out.faces.row(k) << f0, f1;
    out.ends.row(k) << from.idx(), to.idx();
    out.geo(k) = (centroid[static_cast<size_t>(f0)] - mid).norm() + (mid - centroid[static_cast<size_t>(f1)]).norm();
    out.length(k) = (b - a).norm();
  }
  return out;
}

MotionDistance motion_distance(const Sequence& sequence, const MotionDistanceOptions& o) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(sequence.base, V0, F);
  const Eigen::MatrixX4d inverses = edge_matrix_inverses(V0, F);
  MotionDistance out;
  out.edges = face_edges(sequence.base);
  const FaceEdges& e = out.edges;
  const Eigen::Index E = e.faces.rows(), T = static_cast<Eigen::Index>(sequence.frames.size());

  const Eigen::ArrayXd base_area = signed_areas(V0, F).array(), area = base_area.abs();
  // det F is the signed area ratio: negative on a flipped face, near zero on a collapsed one.
  auto counts = [&](const Eigen::MatrixX2d& V) {
    const Eigen::ArrayXd det = signed_areas(V, F).array() / base_area;
    return ((det >= o.collapse) && (det <= 1 / o.collapse)).eval();
  };

  // First pass: which frames the mesh can follow (only area ratios).
  out.frame_used.assign(static_cast<size_t>(T), false);
  out.folded.resize(T);
  for (Eigen::Index t = 0; t < T; ++t) {
    const auto ok = counts(sequence.frames[static_cast<size_t>(t)]);
    out.folded(t) = (ok.cast<double>() * -1 + 1).matrix().dot(area.matrix()) / area.sum();
    out.frame_used[static_cast<size_t>(t)] = out.folded(t) <= o.fold;
  }
  const auto used = std::count(out.frame_used.begin(), out.frame_used.end(), true);
  if (used == 0)
    throw InputError("no frame of the sequence can be followed by its 2D mesh (every frame folds over " +
                     std::to_string(static_cast<int>(o.fold * 100)) + " % of the area)");
  const int k = std::max(1, static_cast<int>(std::ceil(o.top * static_cast<double>(used))));

  // Second pass: the k largest values per edge, each frame's gradients computed and dropped.
  Eigen::ArrayXXd best = Eigen::ArrayXXd::Constant(E, k, -1);
  for (Eigen::Index t = 0; t < T; ++t) {
    if (!out.frame_used[static_cast<size_t>(t)]) continue;
    const Eigen::MatrixX2d& V = sequence.frames[static_cast<size_t>(t)];
    const Eigen::MatrixX4d G = deformation_gradients(inverses, F, V);
    const auto ok = counts(V);
    for (Eigen::Index i = 0; i < E; ++i) {
      const int a = e.faces(i, 0), b = e.faces(i, 1);
      if (!ok(a) || !ok(b)) continue;
      const double d = (G.row(a) - G.row(b)).squaredNorm() / std::max(e.geo(i), 1e-12);
      Eigen::Index low = 0;
      if (d > best.row(i).minCoeff(&low)) best(i, low) = d;
    }
  }
  out.D.resize(E);
  for (Eigen::Index i = 0; i < E; ++i) {
    double sum = 0;
    int n = 0;
    for (int j = 0; j < k; ++j)
      if (best(i, j) >= 0) sum += best(i, j), ++n;
    out.D(i) = n > 0 ? sum / n : 0.0;
  }
  return out;
}

} // namespace retarget2d
