#include "retarget2d/io/run_export.h"

#include "retarget2d/error.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/match_json.h"
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/io/text_file.h"
#include "retarget2d/io/video_io.h"
#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/match_overlay.h"
#include "retarget2d/render/render_textured.h"

#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>

namespace retarget2d {
namespace {

constexpr int kVideoSide = 1920;       // pixels: what players show
constexpr double kVideoBytes = 1024e6; // the frames the videos and the sheet are made of, all together

} // namespace

RunExport run_export_formats(const std::string& list, const std::string& option) {
  RunExport e;
  e.obj = e.png = e.mp4 = e.gif = false;
  std::stringstream in(list);
  std::string f;
  while (std::getline(in, f, ',')) {
    if (f == "obj")
      e.obj = true;
    else if (f == "png")
      e.png = true;
    else if (f == "mp4")
      e.mp4 = true;
    else if (f == "gif")
      e.gif = true;
    else
      throw InputError(option + " " + list + ": unknown format '" + f + "' (obj, png, mp4, gif)");
  }
  return e;
}

namespace fs = std::filesystem;
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A fresh folder beside `outdir`, removed again unless released.
struct TempDir {
  fs::path path;
  explicit TempDir(const fs::path& outdir) {
    const fs::path parent = outdir.parent_path().empty() ? fs::path(".") : outdir.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) throw InputError(outdir.string() + ": its folder does not exist");
    std::random_device rd;
    for (int attempt = 0; attempt < 16 && path.empty(); ++attempt) {
      const fs::path p = parent / ("." + outdir.filename().string() + ".tmp-" + std::to_string(rd() % 1000000));
      if (fs::create_directory(p, ec)) path = p;
    }
    if (path.empty()) throw InputError(outdir.string() + ": cannot be written (" + ec.message() + ")");
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

} // namespace

RunReport write_run(const Retargeter& rt, const cv::Mat& texture, const std::string& outdir, const RunExport& options,
                    const std::vector<std::pair<std::string, double>>& timings) {
  fs::path out = fs::path(outdir).lexically_normal();
  if (!out.has_filename()) out = out.parent_path(); // "results/" is the folder results
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError(outdir + ": exists and is not a folder");
  TempDir tmp(out);
  const int n = rt.frames();
  const auto progress = [&](const char* stage, int done) {
    if (options.progress) options.progress(stage, done, n);
  };

  // Solve every frame first: the canvas must hold them all.
  auto start = std::chrono::steady_clock::now();
  std::vector<RetargetFrame> frames;
  frames.reserve(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) {
    frames.push_back(rt.frame(t));
    progress("solve", t + 1);
  }
  const double solve_s = seconds_since(start);

  RunReport report;
  report.frames = n;
  nlohmann::json per_frame = nlohmann::json::array();
  for (int t = 0; t < n; ++t) {
    const RetargetFrame& f = frames[static_cast<size_t>(t)];
    report.flipped += f.flipped;
    report.solve_ms += f.solve_ms / n;
    per_frame.push_back({{"frame", t + 1},
                         {"flipped_triangles", f.flipped},
                         {"untangled_triangles", f.untangled},
                         {"energy", f.energy},
                         {"solve_ms", f.solve_ms}});
  }

  start = std::chrono::steady_clock::now();
  write_match(rt.joints().corrected.skeleton, rt.target_skeleton(), rt.match(), rt.options().match,
              (tmp.path / "match.json").string());
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(rt.target(), V0, F);
  if (options.obj) {
    std::vector<Eigen::MatrixX2d> positions;
    for (const auto& f : frames) positions.push_back(f.V);
    fs::create_directory(tmp.path / "mesh");
    write_sequence((tmp.path / "mesh").string(), rt.target(), positions);
  }
  const double obj_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  std::vector<cv::Mat> images;
  if (options.png || options.mp4 || options.gif) {
    Eigen::Vector2d lo = V0.colwise().minCoeff().transpose(), hi = V0.colwise().maxCoeff().transpose();
    for (const auto& f : frames) {
      lo = lo.cwiseMin(f.V.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(f.V.colwise().maxCoeff().transpose());
    }
    const double margin = 0.02 * (hi - lo).maxCoeff();
    const double area = signed_areas(V0, F).cwiseAbs().sum();
    lo.array() -= margin, hi.array() += margin;
    // Even sides: video encoders want them.
    const cv::Size canvas(2 * static_cast<int>(std::ceil((hi.x() - lo.x()) / 2)),
                          2 * static_cast<int>(std::ceil((hi.y() - lo.y()) / 2)));
    if (options.png) fs::create_directory(tmp.path / "frames");
    const std::vector<bool> beside = slit_faces(texture, V0, F);
    const std::vector<std::vector<int>> gussets = boundary_along(options.flanks, V0, F);
    // The videos and the sheet hold every frame at once, at most kVideoSide pixels on the longer side and
    // kVideoBytes in all (the frames' PNGs are written whole, one at a time): a 7221-pixel drawing held 24
    // full frames, 5.7 GB.
    const double fits = std::sqrt(kVideoBytes / (4.0 * n * canvas.area()));
    const double shrink =
        std::min({1.0, kVideoSide / static_cast<double>(std::max(canvas.width, canvas.height)), fits});
    const cv::Size held(std::max(2, 2 * static_cast<int>(canvas.width * shrink / 2)),
                        std::max(2, 2 * static_cast<int>(canvas.height * shrink / 2)));
    for (int t = 0; t < n; ++t) {
      const Eigen::MatrixX2d V = frames[static_cast<size_t>(t)].V.rowwise() - lo.transpose();
      cv::Mat image =
          render_slit(texture, V0, V, F, canvas, options.grow, 0.01 * area, rt.face_order(), beside, gussets);
      if (options.png) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", t + 1);
        write_image(image, (tmp.path / "frames" / name).string());
      }
      if (held != canvas) cv::resize(image, image, held, 0, 0, cv::INTER_AREA);
      images.push_back(std::move(image)); // for the videos and the sheet
      progress("render", t + 1);
    }
  }
  if (options.png) {
    // What a person looks at first: the match, and eight frames of the reference over the target.
    cv::Mat ref_picture;
    cv::cvtColor(mesh_mask(rt.reference().base), ref_picture, cv::COLOR_GRAY2BGRA);
    write_image(match_overlay(ref_picture, rt.joints().corrected.skeleton, texture, rt.target_skeleton(), rt.match()),
                (tmp.path / "match.png").string());
    Eigen::MatrixX2d RV;
    Eigen::MatrixX3i RF;
    mesh_to_matrices(rt.reference().base, RV, RF);
    Eigen::RowVector2d lo = RV.colwise().minCoeff(), hi = RV.colwise().maxCoeff();
    for (const auto& f : rt.reference().frames)
      lo = lo.cwiseMin(f.colwise().minCoeff()), hi = hi.cwiseMax(f.colwise().maxCoeff());
    std::vector<cv::Mat> cells;
    std::vector<std::string> captions;
    const int step = std::max(1, (n + 7) / 8); // eight frames at most
    for (int t = 0; t < n; t += step) {
      cv::Mat cell(static_cast<int>(hi.y() - lo.y()) + 2, static_cast<int>(hi.x() - lo.x()) + 2, CV_8UC4,
                   cv::Scalar(0, 0, 0, 0));
      const Eigen::MatrixX2d& R = rt.reference().frames[static_cast<size_t>(t)];
      for (Eigen::Index f = 0; f < RF.rows(); ++f) {
        cv::Point p[3];
        for (int k = 0; k < 3; ++k)
          p[k] = cv::Point(static_cast<int>(R(RF(f, k), 0) - lo.x()), static_cast<int>(R(RF(f, k), 1) - lo.y()));
        cv::fillConvexPoly(cell, p, 3, cv::Scalar(120, 120, 120, 255), cv::LINE_AA);
      }
      cells.push_back(cell);
      captions.push_back("reference " + std::to_string(t + 1));
    }
    const size_t columns = cells.size();
    for (int t = 0; t < n; t += step) {
      cells.push_back(images[static_cast<size_t>(t)]);
      captions.push_back("target " + std::to_string(t + 1));
    }
    if (!images.empty())
      write_image(contact_sheet(cells, captions, static_cast<int>(columns), 240), (tmp.path / "sheet.png").string());
  }
  if (options.mp4) write_mp4(images, (tmp.path / "animation.mp4").string(), options.fps);
  if (options.gif) write_gif(images, (tmp.path / "animation.gif").string(), options.fps);
  const double render_s = seconds_since(start);

  nlohmann::json times = {{"solve_s", solve_s}, {"obj_s", obj_s}, {"render_s", render_s}};
  for (const auto& [name, s] : timings) times[name] = s;
  const Skeleton& rs = rt.joints().corrected.skeleton;
  const nlohmann::json j = {
      {"format", "retarget2d.report/1"},
      {"frames", n},
      {"mesh", {{"vertices", V0.rows()}, {"faces", F.rows()}}},
      {"skeletons",
       {{"reference", {{"nodes", rs.nodes.size()}, {"bones", rs.bones.size()}}},
        {"target", {{"nodes", rt.target_skeleton().nodes.size()}, {"bones", rt.target_skeleton().bones.size()}}}}},
      {"match", {{"pairs", rt.match().pairs.size()}, {"confidence", rt.match().confidence}}},
      {"root_scale", rt.root_scale()},
      {"carry_gradients", rt.options().carry_gradients},
      {"flipped_triangles", report.flipped},
      {"per_frame", per_frame},
      {"timings", times}};
  report.json = j.dump(1);
  write_text(report.json + "\n", (tmp.path / "report.json").string());

  // Swap the finished folder in: an old OUTDIR goes aside first and is removed once the new one is there.
  std::error_code ec;
  fs::path old;
  if (fs::exists(out)) {
    old = tmp.path.string() + ".old";
    fs::rename(out, old, ec);
    if (ec) throw InputError(outdir + ": cannot be replaced (" + ec.message() + ")");
  }
  fs::rename(tmp.path, out, ec);
  if (ec) {
    const std::string why = ec.message();
    if (!old.empty()) fs::rename(old, out, ec);
    throw InputError(outdir + ": cannot be written (" + why + ")" +
                     (!old.empty() && ec ? "; the previous one is kept as " + old.string() : ""));
  }
  tmp.path.clear();
  if (!old.empty()) fs::remove_all(old, ec);
  return report;
}

} // namespace retarget2d
