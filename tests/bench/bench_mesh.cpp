// Meshing speed: triangles per second at 1k, 10k, 100k and 1M triangles, on one core.
//   bench_mesh [IMAGE]    (default: the real GLID horse from ../shared/data, else a drawn quadruped)
// "search" is the whole mesh_from_foreground call (outline, and every refinement the count search
// takes); "refine" is one Delaunay refinement at the edge bound the search found.
#include "retarget2d/mesh/mesh_from_image.h"
#include "support/test_support.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>

using namespace retarget2d;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string source;
  ForegroundMask fg;
  int width = 0, height = 0;
  const auto data = test::shared_data();
  if (argc > 1 || data) {
    source = argc > 1 ? argv[1] : *data + "/characters/glid/horse/image.png";
    const Image im = read_image(source);
    fg = foreground_mask(im);
    width = im.bgra.cols, height = im.bgra.rows;
  } else {
    source = "drawn quadruped, 2000 px";
    Image im;
    cv::cvtColor(test::quadruped(2000, cv::Scalar::all(0), cv::Scalar::all(255)), im.bgra, cv::COLOR_BGR2BGRA);
    fg = foreground_mask(im);
    width = im.bgra.cols, height = im.bgra.rows;
  }
  std::printf("meshing %s (%dx%d, %.0f foreground pixels)\n", source.c_str(), width, height, fg.area);
  std::printf("%10s %10s %6s %10s %12s %10s %12s\n", "wanted", "triangles", "runs", "search_s", "search_tri/s",
              "refine_s", "refine_tri/s");
  for (int wanted : {1000, 10000, 100000, 1000000}) {
    MeshOptions opt;
    opt.triangles = wanted;
    auto t0 = Clock::now();
    const ImageMesh m = mesh_from_foreground(fg, width, height, opt);
    const double search = std::chrono::duration<double>(Clock::now() - t0).count();
    TriangulateOptions tri;
    tri.max_edge = m.max_edge;
    Eigen::MatrixX2d V;
    Eigen::MatrixX3i F;
    t0 = Clock::now();
    triangulate_outline(m.outline, tri, V, F);
    const double refine = std::chrono::duration<double>(Clock::now() - t0).count();
    const double n = static_cast<double>(m.mesh.n_faces());
    std::printf("%10d %10.0f %6d %10.3f %12.0f %10.3f %12.0f\n", wanted, n, m.triangulations, search, n / search,
                refine, static_cast<double>(F.rows()) / refine);
    std::fflush(stdout);
  }
  return 0;
}
