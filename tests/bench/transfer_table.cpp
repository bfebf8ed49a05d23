// The transfer table (README): the paper's six pairs on the project's characters, in a gallop and a walk,
// each retargeted target scored against the target's own ground-truth motion (the generator posing it with
// the reference's joint angles): flipped triangles, mean vertex error (fraction of the height), silhouette
// IoU against the truth and, for scale, the IoU of the target standing still; matched feet's phase
// (correlation of their horizontal motion with the reference's) and swing (range ratio). Then
// the six gallops with the targets drawn at 600, 1000 and 1600 pixels, self-transfer (each reference
// onto its own drawing) and, with ../shared/data, the real gallop onto the
// cartoon deer and the camel (no truth there: flips, phase and swing only). RETARGET2D_ARTIFACTS=DIR writes
// a contact sheet per row, RETARGET2D_FIGURES=DIR the two figures of the README, RETARGET2D_NO_SLITS=1
// measures the targets without leg slits, RETARGET2D_NO_FLANKS=1 without flank cuts. ms/frame includes the scoring.
//   transfer_table [DATA]
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/render_textured.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/transfer/target_from_image.h"
#include "support/test_support.h"
#include "support/transfer_eval.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>

using namespace retarget2d;

namespace {

struct Target {
  Image image;
  TargetCharacter character;
};

Target target_of(const Image& image, const std::string& name) {
  TargetOptions o;
  o.slits = std::getenv("RETARGET2D_NO_SLITS") == nullptr; // to measure what the slits do
  o.flanks = std::getenv("RETARGET2D_NO_FLANKS") == nullptr;
  return {image, target_from_image(image, name, o)};
}

// A BGRA canvas holding every point of V, with the offset that puts them on it.
cv::Mat canvas_for(const Eigen::MatrixX2d& V, Eigen::RowVector2d& offset) {
  offset = V.colwise().minCoeff().array() - 10;
  const Eigen::RowVector2d size = V.colwise().maxCoeff() - offset;
  return cv::Mat(static_cast<int>(size.y()) + 10, static_cast<int>(size.x()) + 10, CV_8UC4, cv::Scalar(0, 0, 0, 0));
}

// A mesh filled with one colour on a transparent canvas (by default one that holds it).
cv::Mat flat(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const cv::Scalar& colour, cv::Size size = {}) {
  Eigen::RowVector2d o = Eigen::RowVector2d::Zero();
  cv::Mat m = size.area() > 0 ? cv::Mat(size, CV_8UC4, cv::Scalar(0, 0, 0, 0)) : canvas_for(V, o);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    cv::Point p[3];
    for (int k = 0; k < 3; ++k)
      p[k] = cv::Point(static_cast<int>(V(F(f, k), 0) - o.x()), static_cast<int>(V(F(f, k), 1) - o.y()));
    cv::fillConvexPoly(m, p, 3, colour, cv::LINE_AA);
  }
  return m;
}

// Eight frames: the reference (grey), the retargeted target (textured) and, when there is one, the
// target's own ground-truth motion (blue).
void sheet(const Retargeter& rt, const Target& target, const Sequence* truth, const std::string& path) {
  Eigen::MatrixX2d V0, RV, GV;
  Eigen::MatrixX3i F, RF, GF;
  mesh_to_matrices(rt.target(), V0, F);
  mesh_to_matrices(rt.reference().base, RV, RF);
  if (truth) mesh_to_matrices(truth->base, GV, GF);
  const std::vector<std::vector<int>> gussets = boundary_along(target.character.flanks, V0, F);
  std::vector<cv::Mat> rows[3];
  for (int t = 0; t < rt.frames(); t += std::max(1, (rt.frames() + 7) / 8)) {
    rows[0].push_back(flat(rt.reference().frames[static_cast<size_t>(t)], RF, cv::Scalar(110, 110, 110, 255)));
    const Eigen::MatrixX2d V = rt.frame(t).V;
    Eigen::RowVector2d o;
    const cv::Mat c = canvas_for(V, o);
    rows[1].push_back(render_slit(target.image.bgra, V0, V.rowwise() - o, F, c.size(), 8, 2000, rt.face_order(), {},
                                  gussets));
    if (truth) rows[2].push_back(flat(truth->frames[static_cast<size_t>(t)], GF, cv::Scalar(200, 120, 40, 255)));
  }
  std::vector<cv::Mat> all;
  for (const auto& r : rows) all.insert(all.end(), r.begin(), r.end());
  write_image(contact_sheet(all, {}, static_cast<int>(rows[0].size()), 220), path);
}

void row(const std::string& name, const Retargeter& rt, const Sequence* truth, const Target& target) {
  const auto start = std::chrono::steady_clock::now();
  const test::TransferScore s = test::score_transfer(rt, truth);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / s.frames;
  if (truth)
    std::printf("%-34s %6d %7d %8.2f%% %7.3f %7.3f %7.2f %7.2f %5d %8.2f%% %8.1f\n", name.c_str(), s.frames, s.flipped,
                100 * s.error, s.iou, s.static_iou, s.feet_phase, s.feet_swing, s.feet, 100 * s.feet_error, ms);
  else
    std::printf("%-34s %6d %7d %9s %7s %7s %7.2f %7.2f %5d %9s %8.1f\n", name.c_str(), s.frames, s.flipped, "-", "-",
                "-", s.feet_phase, s.feet_swing, s.feet, "-", ms);
  if (const char* dir = std::getenv("RETARGET2D_ARTIFACTS")) {
    std::filesystem::create_directories(dir);
    sheet(rt, target, truth, std::string(dir) + "/transfer-" + name + ".png");
  }
}

// Eight frames of a motion on one canvas (so they keep one scale in a contact sheet).
std::vector<cv::Mat> strip(const std::vector<Eigen::MatrixX2d>& frames,
                           const std::function<cv::Mat(const Eigen::MatrixX2d&, cv::Size)>& draw) {
  Eigen::RowVector2d lo = frames[0].colwise().minCoeff(), hi = frames[0].colwise().maxCoeff();
  for (const auto& V : frames) lo = lo.cwiseMin(V.colwise().minCoeff()), hi = hi.cwiseMax(V.colwise().maxCoeff());
  lo.array() -= 10, hi.array() += 10;
  std::vector<cv::Mat> out;
  const size_t step = std::max<size_t>(1, (frames.size() + 7) / 8);
  for (size_t t = 0; t < frames.size() && out.size() < 8; t += step)
    out.push_back(
        draw(frames[t].rowwise() - lo, cv::Size(static_cast<int>(hi.x() - lo.x()), static_cast<int>(hi.y() - lo.y()))));
  return out;
}

// The paper's Figs. 18 and 19 on the project's characters: the reference's gallop, then each target.
struct Figure {
  std::vector<cv::Mat> cells;
  std::vector<std::string> captions;
  void add(const std::vector<cv::Mat>& row, const std::string& caption) {
    for (size_t k = 0; k < row.size(); ++k) {
      cells.push_back(row[k]);
      captions.push_back(k == 0 ? caption : "");
    }
  }
};

} // namespace

int main(int argc, char** argv) {
  std::map<std::string, Figure> figures; // by reference animal
  std::printf("%-34s %6s %7s %9s %7s %7s %7s %7s %5s %9s %8s\n", "pair", "frames", "flipped", "error", "iou", "still",
              "phase", "swing", "feet", "foot_err", "ms/frame");
  for (const char* gait : {"gallop", "walk"})
    for (const auto& [ref_animal, tgt_animal] : paper_pairs()) {
      const Motion ref = make_motion(ref_animal, gait), truth = make_motion(tgt_animal, gait);
      const Target t = target_of({truth.character.image, true}, tgt_animal);
      Retargeter rt(test::sequence_of(ref), t.character.mesh.mesh, t.character.skeleton, {}, nullptr,
                    t.character.stems);
      const Sequence gt = test::sequence_of(truth);
      const std::string name = ref_animal + "-" + gait + "_to_" + tgt_animal;
      row(name, rt, &gt, t);
      if (std::string(gait) == "gallop") {
        Figure& fig = figures[ref_animal];
        Eigen::MatrixX2d V0, RV;
        Eigen::MatrixX3i F, RF;
        mesh_to_matrices(rt.target(), V0, F);
        mesh_to_matrices(rt.reference().base, RV, RF);
        const std::vector<std::vector<int>> gussets = boundary_along(t.character.flanks, V0, F);
        if (fig.cells.empty())
          fig.add(strip(rt.reference().frames,
                        [&](const Eigen::MatrixX2d& V, cv::Size size) {
                          return flat(V, RF, cv::Scalar(110, 110, 110, 255), size);
                        }),
                  ref_animal + " (reference)");
        std::vector<Eigen::MatrixX2d> solved;
        for (int f = 0; f < rt.frames(); ++f) solved.push_back(rt.frame(f).V);
        fig.add(strip(solved,
                      [&](const Eigen::MatrixX2d& V, cv::Size size) {
                        return render_slit(t.image.bgra, V0, V, F, size, 8, 2000, rt.face_order(), {}, gussets);
                      }),
                tgt_animal);
      }
      rt.set_transfer(Transfer::Feet);
      row(name + "(feet)", rt, &gt, t);
    }
  if (const char* dir = std::getenv("RETARGET2D_FIGURES")) {
    for (const auto& [animal, fig] : figures)
      write_image(contact_sheet(fig.cells, fig.captions, 8, 200),
                  std::string(dir) + "/transfer-" + animal + "-gallop.png");
    std::printf("figures: %s/transfer-{horse,panther}-gallop.png\n", dir);
  }
  // The same gallops with each target drawn at another size (its truth with it): the skeleton found at
  // each size may differ by a node, the transfer should not.
  std::map<std::string, Sequence> gallops; // by reference animal
  for (const auto& [ref_animal, tgt_animal] : paper_pairs()) {
    std::printf("%-44s", (ref_animal + "-gallop_to_" + tgt_animal + " at 600/1000/1600 px").c_str());
    if (!gallops.count(ref_animal)) gallops.emplace(ref_animal, test::sequence_of(make_motion(ref_animal, "gallop")));
    const Sequence& reference = gallops.at(ref_animal);
    for (const int width : {600, 1000, 1600}) {
      MotionOptions mo;
      mo.width = width;
      const Motion truth = make_motion(tgt_animal, "gallop", mo);
      const Target t = target_of({truth.character.image, true}, tgt_animal);
      const Retargeter rt(reference, t.character.mesh.mesh, t.character.skeleton, {}, nullptr, t.character.stems);
      const Sequence gt = test::sequence_of(truth);
      const test::TransferScore s = test::score_transfer(rt, &gt);
      std::printf(" %6.2f%% (%d flipped)", 100 * s.error, s.flipped);
    }
    std::printf("\n");
  }
  for (const char* animal : {"horse", "panther", "camel", "cat"})
    for (const char* gait : {"gallop", "walk"}) {
      const Motion ref = make_motion(animal, gait);
      const Target t = target_of({ref.character.image, true}, animal);
      const Sequence seq = test::sequence_of(ref);
      const Retargeter rt(seq, t.character.mesh.mesh, t.character.skeleton, {}, nullptr, t.character.stems);
      row(std::string(animal) + "-" + gait + "_to_self", rt, &seq, t);
    }
  const auto data = argc > 1 ? std::optional<std::string>(argv[1]) : test::shared_data();
  if (!data) {
    std::printf("real data: skipped (no ../shared/data)\n");
    return 0;
  }
  const Sequence gallop = read_sequence(*data + "/motion/sumner_gallop_2d/horse");
  const MotionJoints joints = motion_joints(gallop);
  for (const auto& [name, path] :
       {std::pair<std::string, std::string>{"sumner-horse_to_glid-deer", "/characters/glid/deer/image.png"},
        {"sumner-horse_to_sumner-camel", "/motion/sumner_gallop_2d/camel/image.png"}}) {
    const Target t = target_of(read_image(*data + path), name);
    Retargeter rt(gallop, t.character.mesh.mesh, t.character.skeleton, {}, &joints, t.character.stems);
    row(name, rt, nullptr, t);
    rt.set_transfer(Transfer::Feet);
    row(name + "(feet)", rt, nullptr, t);
  }
  // Robustness: the project's horse gallop onto every MPEG-7 silhouette (no truth, no drawing): each run
  // completes; how many triangles turn over, and whether the matched feet move in phase.
  const Motion horse = make_motion("horse", "gallop");
  const Sequence reference = test::sequence_of(horse);
  const MotionJoints horse_joints = motion_joints(reference);
  std::vector<int> flips;
  int in_phase = 0, runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(*data + "/silhouettes/mpeg7")) {
    if (entry.path().extension() != ".gif") continue;
    const Target t = target_of(read_image(entry.path().string()), entry.path().filename().string());
    const Retargeter rt(reference, t.character.mesh.mesh, t.character.skeleton, {}, &horse_joints, t.character.stems);
    const test::TransferScore s = test::score_transfer(rt, nullptr);
    flips.push_back(s.flipped), in_phase += s.feet_phase > 0.9, ++runs;
  }
  std::sort(flips.begin(), flips.end());
  if (runs > 0)
    std::printf("horse gallop onto %d MPEG-7 silhouettes: all complete; turned triangles over 24 frames: none on %ld, "
                "median %d, most %d; feet in phase (> 0.9) on %d\n",
                runs, std::count(flips.begin(), flips.end(), 0), flips[flips.size() / 2], flips.back(), in_phase);
  return 0;
}
