// The second translation unit that includes CGAL (Delaunay only): keep CGAL out of the others.
#include "retarget2d/skeleton/medial_axis.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <unordered_map>

namespace retarget2d {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;

} // namespace

MedialAxis pruned_medial_axis(const Eigen::MatrixX2d& S, const std::vector<int>& part, const cv::Mat& mask) {
  std::vector<std::pair<K::Point_2, int>> pts;
  pts.reserve(S.rows());
  for (Eigen::Index i = 0; i < S.rows(); ++i) pts.emplace_back(K::Point_2(S(i, 0), S(i, 1)), static_cast<int>(i));
  Delaunay dt;
  dt.insert(pts.begin(), pts.end());

  MedialAxis axis;
  std::unordered_map<Delaunay::Face_handle, int> id;
  std::vector<Eigen::Vector2d> points;
  std::vector<double> radius;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const K::Point_2 c = dt.circumcenter(f);
    const int x = static_cast<int>(std::floor(c.x())), y = static_cast<int>(std::floor(c.y()));
    if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows || !mask.at<uchar>(y, x)) continue;
    id[f] = static_cast<int>(points.size());
    points.emplace_back(c.x(), c.y());
    radius.push_back(std::sqrt(CGAL::squared_distance(c, f->vertex(0)->point())));
  }
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const Delaunay::Face_handle f = e->first, g = f->neighbor(e->second);
    const auto a = id.find(f), b = id.find(g);
    if (a == id.end() || b == id.end()) continue;
    const int p = f->vertex(Delaunay::cw(e->second))->info(), q = f->vertex(Delaunay::ccw(e->second))->info();
    if (part[p] != part[q]) axis.edges.push_back({a->second, b->second});
  }
  axis.points.resize(static_cast<Eigen::Index>(points.size()), 2);
  axis.radius.resize(static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i) {
    axis.points.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
    axis.radius(static_cast<Eigen::Index>(i)) = radius[i];
  }
  return axis;
}

} // namespace retarget2d
