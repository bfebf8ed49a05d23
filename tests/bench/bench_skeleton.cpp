// Skeleton extraction speed: one 512, 1024 and 2048 pixel mask of the same character, on one core.
//   bench_skeleton [IMAGE]   (default: the real GLID horse from ../shared/data, else the project's horse)
#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "support/test_support.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace retarget2d;

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  std::string path = argc > 1 ? argv[1] : std::string(RETARGET2D_SOURCE_DIR) + "/data/characters/horse/image.png";
  if (argc == 1)
    if (const auto data = test::shared_data()) path = *data + "/characters/glid/horse/image.png";
  const cv::Mat mask = foreground_mask(read_image(path)).mask;
  std::printf("skeleton of %s (%dx%d), one core, best of 7\n", path.c_str(), mask.cols, mask.rows);
  for (const int side : {512, 1024, 2048}) {
    const double s = static_cast<double>(side) / std::max(mask.cols, mask.rows);
    cv::Mat m;
    cv::resize(mask, m, cv::Size(), s, s, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    m = m > 127;
    double best = 1e9;
    Skeleton sk;
    for (int run = 0; run < 7; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      sk = skeleton_from_mask(m);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("  %4dx%-4d  %6.1f ms   %zu nodes, %zu bones   (goal at 1024: 50 ms, ratio %.2f)\n", m.cols, m.rows,
                best * 1000, sk.nodes.size(), sk.bones.size(), best * 1000 / 50);
  }
}
