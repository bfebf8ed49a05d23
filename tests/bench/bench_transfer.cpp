// The cached deformation solve per frame, on one core, against refactorising every frame: regular meshes of
// 10k, 100k and 1M triangles, per-face target rotations that change every frame, three soft constraints.
// Goals: the cached frame at least 15 times faster than refactorising at 10k; 100k in 8 ms or less
// (frame_ms: the median of 10 frames).
//   bench_transfer
// Then the whole Retargeter::frame on a real target mesh of 2k, 10k and 100k triangles.
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/transfer/deformation_solver.h"
#include "retarget2d/transfer/retargeter.h"
#include "retarget2d/transfer/target_from_image.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace retarget2d;
using Clock = std::chrono::steady_clock;

namespace {

// An n by n grid of unit squares cut into 2 n^2 triangles.
void grid(int n, Eigen::MatrixX2d& V, Eigen::MatrixX3i& F) {
  V.resize((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << i, j;
  F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      F.row(f++) << a, b, c;
      F.row(f++) << a, c, d;
    }
}

double seconds(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

} // namespace

int main() {
  std::printf("%10s %12s %12s %14s %8s   %s\n", "triangles", "factor_s", "frame_ms", "refactor_ms", "ratio", "goal");
  for (const int n : {71, 224, 708}) {
    Eigen::MatrixX2d V0;
    Eigen::MatrixX3i F;
    grid(n, V0, F);
    const Eigen::VectorXi pinned = (Eigen::VectorXi(3) << 0, n, static_cast<int>(V0.rows()) - 1).finished();
    auto frame = [&](int t, Eigen::MatrixX4d& G, Eigen::MatrixX2d& P) {
      G.resize(F.rows(), 4);
      for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const double a = 0.2 * std::sin(0.3 * t + V0(F(f, 0), 0) / n * 6);
        G.row(f) << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
      }
      P.resize(3, 2);
      for (int c = 0; c < 3; ++c) P.row(c) = V0.row(pinned(c)) + Eigen::RowVector2d(t, 0);
    };
    auto t0 = Clock::now();
    DeformationSolver s;
    deformation_precompute(V0, F, pinned, 1e-3, s);
    const double factor = seconds(t0);
    const int frames = 10;
    Eigen::MatrixX4d G;
    Eigen::MatrixX2d P;
    double refactor = 0, check = 0;
    std::vector<double> cached;
    for (int t = 0; t < frames; ++t) {
      frame(t, G, P); // the gradients are the transfer stage's work, not the solve's
      t0 = Clock::now();
      check += deformation_solve(s, G, P)(0, 0);
      cached.push_back(seconds(t0));
    }
    const int baseline = n < 500 ? frames : 2; // refactorising 1M triangles is slow: two frames tell
    for (int t = 0; t < baseline; ++t) {
      frame(t, G, P);
      t0 = Clock::now();
      check += deformation_transfer(V0, F, G, pinned, P, 1e-3)(0, 0);
      refactor += seconds(t0);
    }
    // The median frame: on a shared machine a few frames slowed by other work move the mean by a third.
    std::sort(cached.begin(), cached.end());
    const double per = 1000 * cached[cached.size() / 2], base = 1000 * refactor / baseline;
    const char* goal = F.rows() < 20000 ? "ratio >= 15" : F.rows() < 200000 ? "frame <= 8 ms" : "measured";
    std::printf("%10ld %12.3f %12.2f %14.2f %8.1f   %s\n", static_cast<long>(F.rows()), factor, per, base, base / per,
                goal);
    if (!std::isfinite(check)) return 1;
  }

  // The whole frame the viewer asks for while it plays: bone changes, the per-triangle matrices (blended),
  // the right-hand side, the solve and the flip count; the project's horse gallop onto the camel drawing.
  std::printf("\n%10s %12s %12s   %s\n", "triangles", "prepare_s", "frame_ms",
              "(Retargeter::frame, horse gallop onto the camel)");
  const std::string data = RETARGET2D_SOURCE_DIR "/data";
  const Sequence gallop = read_sequence(data + "/motions/horse-gallop");
  const MotionJoints joints = motion_joints(gallop);
  const Image camel = read_image(data + "/characters/camel/image.png");
  for (const int triangles : {2000, 10000, 100000}) {
    TargetOptions o;
    o.triangles = triangles;
    const TargetCharacter target = target_from_image(camel, "camel", o);
    // As shipped, and with the nodes left free (node_weight 0), for what holding them costs.
    for (const double node_weight : {RetargetOptions{}.node_weight, 0.0}) {
      RetargetOptions ro;
      ro.node_weight = node_weight;
      auto t0 = Clock::now();
      const Retargeter rt(gallop, target.mesh.mesh, target.skeleton, ro, &joints, target.stems);
      const double prepare = seconds(t0);
      t0 = Clock::now();
      int flipped = 0, untangled = 0;
      for (int t = 0; t < rt.frames(); ++t) {
        const RetargetFrame f = rt.frame(t);
        flipped += f.flipped, untangled += f.untangled;
      }
      const double per = 1000 * seconds(t0) / rt.frames();
      std::printf("%10ld %12.2f %12.2f   %d flipped (%d turned back by the repairs' untangling)%s\n",
                  static_cast<long>(target.mesh.mesh.n_faces()), prepare, per, flipped, untangled,
                  node_weight > 0 ? "" : ", nodes free");
    }
  }
}
