#include "retarget2d/synth/sheets.h"

#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/render_textured.h"
#include "retarget2d/render/skeleton_overlay.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace retarget2d {

cv::Mat cast_sheet(unsigned seeds, bool skeletons) {
  std::vector<cv::Mat> images;
  std::vector<std::string> captions;
  for (const std::string& animal : animal_names())
    for (unsigned seed = 0; seed < seeds; ++seed) {
      const cv::Mat image = draw_character(animal_anatomy(animal, seed), 600).image;
      if (skeletons) {
        cv::Mat alpha;
        cv::extractChannel(image, alpha, 3);
        images.push_back(skeleton_overlay(image, skeleton_from_mask(alpha), 600));
      } else {
        images.push_back(image);
      }
      captions.push_back(seed == 0 ? animal : animal + " " + std::to_string(seed));
    }
  return contact_sheet(images, captions, seeds == 1 ? 4 : static_cast<int>(seeds), 280);
}

cv::Mat motion_sheet(const Motion& m) {
  constexpr int kFrames = 8;
  Eigen::MatrixX2d T;
  Eigen::MatrixX3i F;
  mesh_to_matrices(m.mesh, T, F);
  // One canvas holding every frame, so the strip shows the motion against a fixed ground.
  Eigen::Vector2d lo = T.colwise().minCoeff(), hi = T.colwise().maxCoeff();
  for (const auto& V : m.frames) {
    lo = lo.cwiseMin(V.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(V.colwise().maxCoeff().transpose());
  }
  const Eigen::Vector2d pad = Eigen::Vector2d::Constant(0.02 * (hi - lo).maxCoeff());
  lo -= pad, hi += pad;
  const cv::Size canvas(static_cast<int>(std::ceil(hi.x() - lo.x())), static_cast<int>(std::ceil(hi.y() - lo.y())));
  std::vector<int> order(F.rows());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return m.face_layers[a] < m.face_layers[b]; });
  std::vector<cv::Mat> frames;
  std::vector<std::string> captions;
  for (int i = 0; i < kFrames; ++i) {
    const size_t k = static_cast<size_t>(i) * m.frames.size() / kFrames;
    frames.push_back(render_textured(m.character.image, T, m.frames[k].rowwise() - lo.transpose(), F, canvas, order));
    captions.push_back(
        (i == 0 ? m.animal + " " + m.gait + (m.recipe == "smooth" ? "" : " (" + m.recipe + ")") + ", " : "") +
        "frame " + std::to_string(k + 1));
  }
  return contact_sheet(frames, captions, kFrames, 220);
}

} // namespace retarget2d
