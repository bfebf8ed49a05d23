#include "retarget2d/mesh/mesh_from_image.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {
namespace {

// Refined meshes have about this many triangles per (area / max_edge^2): the first guess of the search.
constexpr double kTrianglesPerEdgeArea = 3.0;
// Counts within this relative error end the search (the contract is 15 %; the slack absorbs the outline).
constexpr double kCountTolerance = 0.04;
constexpr int kCalibrationCount = 20'000;
constexpr int kMaxRuns = 10;

struct Run {
  double max_edge;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
};

// Secant search in log(edge) against log(count), starting at `max_edge`. Keeps the closest run.
Run refine_to_count(const Outline& outline, int goal, double max_edge, const TriangulateOptions& base, int& runs) {
  Run best{0, {}, {}};
  double best_err = INFINITY, prev_edge = 0, prev_count = 0;
  double slope = -2; // count ~ edge^-2 away from the outline
  for (int i = 0; i < kMaxRuns; ++i) {
    TriangulateOptions opt = base;
    opt.max_edge = max_edge;
    if (opt.min_angle > kGuaranteedMinAngle) opt.max_vertices = 20 * static_cast<std::size_t>(goal) + 10000;
    Run run{max_edge, {}, {}};
    triangulate_outline(outline, opt, run.V, run.F);
    ++runs;
    const double count = static_cast<double>(run.F.rows());
    const double err = std::abs(count / goal - 1);
    if (err < best_err) best_err = err, best = std::move(run);
    if (err < kCountTolerance) break;
    if (prev_edge > 0) {
      // The outline alone holds the count: a longer edge bound changes nothing.
      if (std::abs(count - prev_count) < 0.005 * count) break;
      slope = std::clamp(std::log(count / prev_count) / std::log(max_edge / prev_edge), -4.0, -0.25);
    }
    prev_edge = max_edge, prev_count = count;
    max_edge *= std::pow(goal / count, 1.0 / slope);
  }
  return best;
}

} // namespace

ImageMesh mesh_from_foreground(const ForegroundMask& foreground, int width, int height, const MeshOptions& options) {
  if (options.triangles < kMinTriangles || options.triangles > kMaxTriangles)
    throw InputError("--triangles must lie between " + std::to_string(kMinTriangles) + " and " +
                     std::to_string(kMaxTriangles));
  ImageMesh out;
  out.foreground = foreground;
  out.width = width, out.height = height;
  const cv::Rect box = cv::boundingRect(foreground.mask);
  out.size = std::max(box.width, box.height);

  auto edge_for = [&](int count) { return std::sqrt(kTrianglesPerEdgeArea * foreground.area / count); };
  out.tolerance = std::max(options.tolerance * out.size, 0.1 * edge_for(options.triangles));
  out.outline = outline_from_mask(foreground.mask, out.tolerance);

  TriangulateOptions base;
  base.min_angle = options.min_angle;
  double start = edge_for(options.triangles);
  if (options.triangles > kCalibrationCount) {
    const Run cal =
        refine_to_count(out.outline, kCalibrationCount, edge_for(kCalibrationCount), base, out.triangulations);
    start = cal.max_edge * std::sqrt(static_cast<double>(cal.F.rows()) / options.triangles);
  }
  Run run = refine_to_count(out.outline, options.triangles, start, base, out.triangulations);
  out.max_edge = run.max_edge;
  out.mesh = mesh_from_matrices(run.V, run.F);
  set_image_texcoords(out.mesh, width, height);
  return out;
}

ImageMesh mesh_from_image(const Image& image, const std::string& name, const MeshOptions& options) {
  try {
    return mesh_from_foreground(foreground_mask(image, options.mask), image.bgra.cols, image.bgra.rows, options);
  } catch (const InputError& e) {
    rethrow_with_file(name, e);
  }
}

ImageMesh mesh_from_image(const std::string& path, const MeshOptions& options) {
  return mesh_from_image(read_image(path), path, options);
}

} // namespace retarget2d
