#include "commands.h"

#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/mesh_io.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/mesh/mesh_quality.h"
#include "retarget2d/render/mesh_overlay.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace retarget2d::cli {

int mesh_command(const MeshArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  check_writable(args.output);
  if (!args.overlay.empty()) check_writable(args.overlay);
  MeshOptions options;
  options.triangles = args.triangles;
  options.min_angle = args.min_angle;
  const Image image = read_image(args.image);
  const ImageMesh result = mesh_from_image(image, args.image, options);
  if (result.foreground.touches_border)
    std::cerr << "warning: " << args.image
              << ": the character touches the image border; its outline follows the border there\n";
  write_mesh(result.mesh, args.output);
  if (!args.overlay.empty()) write_image(mesh_overlay(image.bgra, result.mesh, args.min_angle), args.overlay);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (args.json) {
    const MeshQuality q = mesh_quality(result.mesh, args.min_angle);
    const auto source = result.foreground.source;
    const char* foreground = source == ForegroundMask::Source::Alpha    ? "alpha"
                             : source == ForegroundMask::Source::Colour ? "colour"
                                                                        : "strokes";
    const nlohmann::json summary = {
        {"image", args.image},
        {"output", args.output},
        {"vertices", q.vertices},
        {"triangles", q.triangles},
        {"requested_triangles", args.triangles},
        {"smallest_angle", q.smallest_angle},
        {"min_angle", args.min_angle},
        {"below_min_angle", q.below_min_angle},
        {"components", q.components},
        {"boundary_loops", q.boundary_loops},
        {"holes", q.holes},
        {"manifold", q.manifold},
        {"coverage", q.area / result.foreground.area},
        {"foreground", foreground},
        {"foreground_area", result.foreground.area},
        {"holes_filled", result.foreground.holes_filled},
        {"touches_border", result.foreground.touches_border},
        {"size", result.size},
        {"tolerance", result.tolerance},
        {"max_edge", result.max_edge},
        {"triangulations", result.triangulations},
        {"seconds", seconds},
    };
    std::cout << summary.dump() << "\n";
  }
  return 0;
}

} // namespace retarget2d::cli
