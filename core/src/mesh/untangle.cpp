#include "retarget2d/mesh/untangle.h"

#include "retarget2d/mesh/cotan_laplacian.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

namespace retarget2d {

void untangle_precompute(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& V0, UntangleData& data) {
  data.F = F, data.V0 = V0;
  data.rest = signed_areas(V0, F);
  data.faces.assign(static_cast<size_t>(V0.rows()), {});
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) data.faces[static_cast<size_t>(F(f, k))].push_back(f);
  // An edge of one face only is on the outline.
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.push_back(std::minmax(F(f, k), F(f, (k + 1) % 3)));
  std::sort(edges.begin(), edges.end());
  data.outline.assign(static_cast<size_t>(V0.rows()), false);
  for (size_t i = 0; i < edges.size(); ++i)
    if ((i == 0 || edges[i] != edges[i - 1]) && (i + 1 == edges.size() || edges[i] != edges[i + 1]))
      data.outline[static_cast<size_t>(edges[i].first)] = data.outline[static_cast<size_t>(edges[i].second)] = true;
}

int untangle(Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& V0, int sweeps) {
  UntangleData data;
  untangle_precompute(F, V0, data);
  return untangle_solve(data, V, sweeps);
}

int untangle_solve(const UntangleData& data, Eigen::MatrixX2d& V, int sweeps) {
  const Eigen::MatrixX3i& F = data.F;
  const Eigen::MatrixX2d& V0 = data.V0;
  const Eigen::VectorXd& rest = data.rest;
  const auto& faces = data.faces;
  // Area now over area at rest: positive where the triangle keeps its orientation.
  auto ratio = [&](Eigen::Index f) {
    const Eigen::RowVector2d a = V.row(F(f, 1)) - V.row(F(f, 0)), b = V.row(F(f, 2)) - V.row(F(f, 0));
    return 0.5 * (a.x() * b.y() - a.y() * b.x()) / rest(f);
  };
  auto turned = [&] {
    std::vector<Eigen::Index> out;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      if (!(ratio(f) > 0)) out.push_back(f);
    return out;
  };
  std::vector<Eigen::Index> bad = turned();
  if (bad.empty()) return 0;
  // (triangles turned over, the least ratio) around v: lexicographically better is fewer, then less crushed.
  auto state = [&](int v) {
    int count = 0;
    double least = INFINITY;
    for (const Eigen::Index f : faces[static_cast<size_t>(v)]) {
      const double r = ratio(f);
      count += !(r > 0), least = std::min(least, r);
    }
    return std::make_pair(count, least);
  };
  // The vertices of the turned triangles, and a set grown by the vertices of the faces around it.
  auto corners_of = [&](const std::vector<Eigen::Index>& turned_faces) {
    std::set<int> out;
    for (const Eigen::Index f : turned_faces)
      for (int k = 0; k < 3; ++k) out.insert(F(f, k));
    return out;
  };
  auto grown = [&](const std::set<int>& vertices) {
    std::set<int> out = vertices;
    for (const int v : vertices)
      for (const Eigen::Index f : faces[static_cast<size_t>(v)])
        for (int k = 0; k < 3; ++k) out.insert(F(f, k));
    return out;
  };
  for (int sweep = 0; sweep < sweeps && !bad.empty(); ++sweep) {
    const std::set<int> moving = sweep >= 2 ? grown(corners_of(bad)) : corners_of(bad);
    for (const int v : moving) {
      std::set<int> next;
      for (const Eigen::Index f : faces[static_cast<size_t>(v)])
        for (int k = 0; k < 3; ++k)
          if (F(f, k) != v) next.insert(F(f, k));
      Eigen::RowVector2d mean = Eigen::RowVector2d::Zero(), mean0 = Eigen::RowVector2d::Zero();
      for (const int u : next) mean += V.row(u), mean0 += V0.row(u);
      mean /= static_cast<double>(next.size()), mean0 /= static_cast<double>(next.size());
      // The rotation that best carries the neighbours' rest positions onto their present ones (2D Procrustes).
      Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
      for (const int u : next) H += (V0.row(u) - mean0).transpose() * (V.row(u) - mean);
      const double angle = std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));
      Eigen::Matrix2d R;
      R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
      const Eigen::RowVector2d fit = mean + (V0.row(v) - mean0) * R.transpose();
      const Eigen::RowVector2d from = V.row(v);
      auto best = state(v);
      Eigen::RowVector2d to = from;
      for (const Eigen::RowVector2d& goal : {mean, fit})
        for (const double t : {1.0, 0.75, 0.5, 0.25, 0.125}) {
          V.row(v) = from + t * (goal - from);
          const auto s = state(v);
          if (s.first < best.first || (s.first == best.first && s.second > best.second)) best = s, to = V.row(v);
        }
      V.row(v) = to;
    }
    bad = turned();
  }
  // A tangle the vertices cannot undo one at a time (a crease where a leg swings into the belly, its rim
  // crushed): the region around it is laid out anew with its rim held, each vertex at the mean of its
  // neighbours (Tutte's layout: it folds nothing where the rim is not too bent), one ring wider while
  // tangles are left, and kept only when fewer triangles turn over. Laid out along its rest edges turned
  // by the rim's rotation instead, the crushed region overshot its rim: never fewer turned over.
  // The region `ids` laid out anew, kept when fewer triangles turn over.
  auto lay_out = [&](const std::vector<int>& ids) {
    std::vector<int> index(static_cast<size_t>(V.rows()), -1);
    for (size_t i = 0; i < ids.size(); ++i) index[static_cast<size_t>(ids[i])] = static_cast<int>(i);
    // The uniform Laplacian over the edges of the region's faces; its neighbours outside are held.
    std::set<std::pair<int, int>> edges;
    for (const int v : ids)
      for (const Eigen::Index f : faces[static_cast<size_t>(v)])
        for (int k = 0; k < 3; ++k) edges.insert(std::minmax(F(f, k), F(f, (k + 1) % 3)));
    const Eigen::Index n = static_cast<Eigen::Index>(ids.size());
    std::vector<Eigen::Triplet<double>> L;
    Eigen::MatrixX2d held = Eigen::MatrixX2d::Zero(n, 2);
    int rim = 0;
    for (const auto& [p, q] : edges)
      for (const auto& [i, j] : {std::make_pair(p, q), std::make_pair(q, p)}) {
        const int row = index[static_cast<size_t>(i)];
        if (row < 0) continue;
        L.emplace_back(row, row, 1.0);
        if (index[static_cast<size_t>(j)] >= 0)
          L.emplace_back(row, index[static_cast<size_t>(j)], -1.0);
        else
          held.row(row) += V.row(j), ++rim;
      }
    if (n == 0 || rim < 3) return false; // the whole mesh: nothing to hold it
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(L.begin(), L.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::MatrixX2d X = solver.solve(held), before = V;
    for (Eigen::Index i = 0; i < n; ++i) V.row(ids[static_cast<size_t>(i)]) = X.row(i);
    std::vector<Eigen::Index> now = turned();
    if (now.size() >= bad.size()) {
      V = before;
      return false;
    }
    bad.swap(now);
    return true;
  };
  for (int rings = 1; rings <= 4 && sweeps > 0 && !bad.empty(); ++rings) {
    std::set<int> inner = corners_of(bad);
    for (int r = 0; r < rings; ++r) inner = grown(inner);
    // First with the outline's vertices held as well: Tutte's layout wants its whole rim fixed, and an
    // outline vertex left free, with no held neighbour beyond it, can be pulled in and fold the region
    // (the Sumner camel's hind leg where it meets the belly). Then free, for a tangle of the outline itself.
    std::vector<int> inside;
    for (const int v : inner)
      if (!data.outline[static_cast<size_t>(v)]) inside.push_back(v);
    if (!lay_out(inside)) lay_out(std::vector<int>(inner.begin(), inner.end()));
  }
  return static_cast<int>(bad.size());
}

} // namespace retarget2d
