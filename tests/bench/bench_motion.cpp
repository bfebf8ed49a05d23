// Reference-motion speed and memory: deformation gradients and motion distance D for 24 frames of meshes of
// 10k and 100k triangles (the goal: 100k in under a second on one core), then the whole joints stage.
// The frames are the drawn horse's mesh bent by a travelling wave, so every face moves differently.
//   bench_motion
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/motion/motion_joints.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace retarget2d;
using Clock = std::chrono::steady_clock;

namespace {

// Peak resident memory of this process so far, in MiB (Linux).
double peak_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024;
  return 0;
}

} // namespace

int main() {
  const DrawnCharacter horse = draw_character(animal_anatomy("horse"), 2000);
  std::printf("%10s %8s %12s %10s %12s %10s\n", "triangles", "frames", "gradients+D", "goal", "whole_stage",
              "peak_MiB");
  for (const int wanted : {10000, 100000}) {
    MeshOptions mo;
    mo.triangles = wanted;
    Sequence s;
    s.base = mesh_from_image(Image{horse.image, true}, "horse", mo).mesh;
    Eigen::MatrixX2d V0;
    Eigen::MatrixX3i F;
    mesh_to_matrices(s.base, V0, F);
    const double size = V0.col(0).maxCoeff() - V0.col(0).minCoeff();
    for (int t = 0; t < 24; ++t) {
      Eigen::MatrixX2d V = V0;
      for (Eigen::Index v = 0; v < V.rows(); ++v)
        V(v, 1) += 0.03 * size * std::sin(2 * M_PI * (V0(v, 0) / size * 2 + t / 24.0));
      s.frames.push_back(V);
    }
    auto t0 = Clock::now();
    const MotionDistance d = motion_distance(s);
    const double distance = std::chrono::duration<double>(Clock::now() - t0).count();
    t0 = Clock::now();
    const MotionJoints m = motion_joints(s);
    const double whole = std::chrono::duration<double>(Clock::now() - t0).count();
    std::printf("%10zu %8zu %11.3fs %10s %11.3fs %10.0f\n", s.base.n_faces(), s.frames.size(), distance,
                wanted == 100000 ? "< 1 s" : "", whole, peak_mib());
    if (d.D.size() == 0 || m.parts.size() == 0) return 1;
  }
}
