// The one translation unit that includes CGAL: it is slow to compile.
#include "retarget2d/mesh/triangulate_outline.h"

#include "retarget2d/error.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <queue>

namespace retarget2d {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;

// Marks faces inside the outline: those reached from the infinite face across an odd number of constraints.
void mark_inside(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(false);
  std::unordered_map<CDT::Face_handle, int> level;
  std::queue<CDT::Face_handle> frontier, next;
  frontier.push(cdt.infinite_face());
  level[cdt.infinite_face()] = 0;
  for (int depth = 0; !frontier.empty(); ++depth, std::swap(frontier, next)) {
    while (!frontier.empty()) {
      CDT::Face_handle f = frontier.front();
      frontier.pop();
      f->set_in_domain(depth % 2 == 1);
      for (int i = 0; i < 3; ++i) {
        CDT::Face_handle n = f->neighbor(i);
        if (level.count(n)) continue;
        const bool crosses = cdt.is_constrained({f, i});
        level[n] = depth + (crosses ? 1 : 0);
        (crosses ? next : frontier).push(n);
      }
    }
  }
}

} // namespace

void triangulate_outline(const Outline& outline, const TriangulateOptions& options, Eigen::MatrixX2d& V,
                         Eigen::MatrixX3i& F) {
  if (outline.loops.empty()) throw InputError("nothing to triangulate: the outline is empty");
  if (options.min_angle <= 0 || options.min_angle >= 60)
    throw InputError("the minimum angle must lie between 0 and 60 degrees");
  if (options.min_angle > kGuaranteedMinAngle && options.max_vertices == 0)
    throw InputError("a minimum angle over 20.7 degrees needs a vertex budget");

  CDT cdt;
  for (const Eigen::MatrixX2d& loop : outline.loops) {
    std::vector<K::Point_2> pts;
    pts.reserve(loop.rows());
    for (Eigen::Index i = 0; i < loop.rows(); ++i) pts.emplace_back(loop(i, 0), loop(i, 1));
    cdt.insert_constraint(pts.begin(), pts.end(), true);
  }
  mark_inside(cdt);

  const double s = std::sin(options.min_angle * M_PI / 180.0);
  Mesher mesher(cdt, Criteria(s * s, options.max_edge));
  mesher.init(true);
  if (options.max_vertices == 0) {
    mesher.refine_mesh();
  } else {
    while (mesher.step_by_step_refine_mesh())
      if (cdt.number_of_vertices() > options.max_vertices)
        throw InputError("refinement to " + std::to_string(options.min_angle) + " degrees does not converge within " +
                         std::to_string(options.max_vertices) + " vertices; ask for a smaller minimum angle");
  }

  int n = 0;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) v->info() = -1;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain())
      for (int k = 0; k < 3; ++k)
        if (f->vertex(k)->info() < 0) f->vertex(k)->info() = n++;
  V.resize(n, 2);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info() >= 0) V.row(v->info()) << v->point().x(), v->point().y();
  std::vector<Eigen::Vector3i> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->is_in_domain()) faces.emplace_back(f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info());
  F.resize(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i) F.row(i) = faces[i].transpose();
}

} // namespace retarget2d
