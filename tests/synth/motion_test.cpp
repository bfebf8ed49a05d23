#include "retarget2d/error.h"
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/synth/motion.h"
#include "retarget2d/synth/sheets.h"
#include "support/test_support.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace retarget2d;
namespace fs = std::filesystem;

namespace {

struct Recipe {
  std::string folder, animal, gait, recipe;
};

// Every motion committed in data/motions, and how it was made (scripts/regenerate-data).
std::vector<Recipe> committed_motions() {
  std::vector<Recipe> out;
  for (const std::string animal : {"horse", "panther", "camel", "cat"})
    for (const std::string gait : {"walk", "gallop"}) out.push_back({animal + "-" + gait, animal, gait, "smooth"});
  out.push_back({"horse-gallop-stretch", "horse", "gallop", "stretch"});
  return out;
}

std::string data_dir() {
  return std::string(RETARGET2D_SOURCE_DIR) + "/data";
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(slurp(path));
}

// Ground-truth node positions of every frame, from joints.json.
std::vector<Eigen::MatrixX2d> truth(const nlohmann::json& j) {
  std::vector<Eigen::MatrixX2d> frames;
  for (const auto& f : j["frames"]) {
    Eigen::MatrixX2d J(f["nodes"].size(), 2);
    for (size_t n = 0; n < f["nodes"].size(); ++n) J.row(n) << f["nodes"][n][0], f["nodes"][n][1];
    frames.push_back(J);
  }
  return frames;
}

// The triangle holding `p` and its barycentric coordinates, or -1 when none does (within `slack` of an edge,
// relative to the barycentric range).
int locate(const Eigen::MatrixX2d& V, const Eigen::MatrixX3i& F, const Eigen::Vector2d& p, Eigen::Vector3d& bary,
           double slack = 0) {
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    Eigen::Matrix2d E;
    E << b - a, c - a;
    if (std::abs(E.determinant()) < 1e-12) continue;
    const Eigen::Vector2d l = E.inverse() * (p - a);
    if (l.x() >= -slack && l.y() >= -slack && l.x() + l.y() <= 1 + slack) {
      bary << 1 - l.x() - l.y(), l.x(), l.y();
      return static_cast<int>(f);
    }
  }
  return -1;
}

} // namespace

TEST(Motion, CommittedDataIsWhatTheGeneratorMakes) {
  for (const Recipe& r : committed_motions()) {
    MotionOptions options;
    options.recipe = r.recipe;
    const Motion m = make_motion(r.animal, r.gait, options);
    test::TempDir tmp;
    write_motion(m, tmp.path());
    const std::string dir = data_dir() + "/motions/" + r.folder;
    std::vector<std::string> made, committed;
    for (const auto& e : fs::directory_iterator(tmp.path())) made.push_back(e.path().filename().string());
    for (const auto& e : fs::directory_iterator(dir)) committed.push_back(e.path().filename().string());
    std::sort(made.begin(), made.end()), std::sort(committed.begin(), committed.end());
    ASSERT_EQ(made, committed) << r.folder;
    for (const std::string& name : made) {
      if (name == "image.png") {
        const cv::Mat a = cv::imread(tmp.file(name), cv::IMREAD_UNCHANGED),
                      b = cv::imread(dir + "/" + name, cv::IMREAD_UNCHANGED);
        ASSERT_EQ(a.size(), b.size()) << r.folder;
        EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0) << r.folder;
      } else {
        EXPECT_TRUE(slurp(tmp.file(name)) == slurp(dir + "/" + name)) << r.folder << "/" << name << " differs";
      }
    }
    const cv::Mat sheet = cv::imread(data_dir() + "/pictures/motion-" + r.folder + ".png", cv::IMREAD_UNCHANGED);
    const cv::Mat drawn = motion_sheet(m);
    ASSERT_EQ(sheet.size(), drawn.size()) << r.folder;
    EXPECT_EQ(cv::norm(sheet, drawn, cv::NORM_INF), 0) << r.folder;
  }
}

TEST(Motion, CommittedSequencesReadBackWholeWithTheirGroundTruth) {
  for (const Recipe& r : committed_motions()) {
    const std::string dir = data_dir() + "/motions/" + r.folder;
    const Sequence seq = read_sequence(dir);
    EXPECT_GE(seq.frames.size(), 24u) << r.folder;
    EXPECT_TRUE(seq.base.has_vertex_texcoords2D()) << r.folder;
    const nlohmann::json j = read_json(dir + "/joints.json");
    EXPECT_EQ(j["format"], "retarget2d.motion-joints/1");
    EXPECT_EQ(j["frames"].size(), seq.frames.size()) << r.folder;
    EXPECT_EQ(j["names"].size(), j["skeleton"]["nodes"].size()) << r.folder;
    for (size_t k = 0; k < seq.frames.size(); ++k) EXPECT_EQ(j["frames"][k]["file"], seq.frame_files[k]);
  }
}

TEST(Motion, NoTriangleInvertsInAnyFrame) {
  for (const Recipe& r : committed_motions()) {
    const Sequence seq = read_sequence(data_dir() + "/motions/" + r.folder);
    Eigen::MatrixX2d V;
    Eigen::MatrixX3i F;
    mesh_to_matrices(seq.base, V, F);
    const Eigen::VectorXd rest = signed_areas(V, F);
    ASSERT_GT(rest.minCoeff(), 0) << r.folder;
    for (size_t k = 0; k < seq.frames.size(); ++k)
      EXPECT_GT(signed_areas(seq.frames[k], F).minCoeff(), 0) << r.folder << " " << seq.frame_files[k];
  }
}

// Joints drawn over in the base pose (listed in joints.json) are left out: the mesh there is what covers them.
TEST(Motion, GroundTruthJointsStayInsideTheSilhouetteAndTheMeshFollowsThem) {
  for (const Recipe& r : committed_motions()) {
    const std::string dir = data_dir() + "/motions/" + r.folder;
    const Sequence seq = read_sequence(dir);
    const auto J = truth(read_json(dir + "/joints.json"));
    Eigen::MatrixX2d V;
    Eigen::MatrixX3i F;
    mesh_to_matrices(seq.base, V, F);
    const double height = V.col(1).maxCoeff() - V.col(1).minCoeff();
    // Each joint carried by the mesh from where it lies in the base pose (its barycentric coordinates).
    const nlohmann::json j = read_json(dir + "/joints.json"), names = j["names"];
    const std::vector<std::string> hidden = j["hidden"];
    auto is_hidden = [&](Eigen::Index n) {
      return std::find(hidden.begin(), hidden.end(), names[n].get<std::string>()) != hidden.end();
    };
    const nlohmann::json skel = read_json(dir + "/skeleton.json");
    std::vector<int> face(skel["nodes"].size());
    std::vector<Eigen::Vector3d> bary(face.size());
    for (size_t n = 0; n < face.size(); ++n) {
      if (is_hidden(static_cast<Eigen::Index>(n))) continue;
      const Eigen::Vector2d p(skel["nodes"][n]["x"].get<double>(), skel["nodes"][n]["y"].get<double>());
      face[n] = locate(V, F, p, bary[n], 0.05);
      ASSERT_GE(face[n], 0) << r.folder << ": " << names[n] << " outside the base mesh";
    }
    double worst = 0;
    std::string worst_at;
    for (size_t k = 0; k < seq.frames.size(); ++k)
      for (Eigen::Index n = 0; n < J[k].rows(); ++n) {
        if (is_hidden(n)) continue;
        Eigen::Vector3d b;
        EXPECT_GE(locate(seq.frames[k], F, J[k].row(n).transpose(), b, 0.05), 0)
            << r.folder << " " << seq.frame_files[k] << ": " << names[n] << " outside the silhouette";
        Eigen::Vector2d carried = Eigen::Vector2d::Zero();
        for (int c = 0; c < 3; ++c) carried += bary[n](c) * seq.frames[k].row(F(face[n], c)).transpose();
        const double drift = (carried - J[k].row(n).transpose()).norm() / height;
        if (drift > worst) worst = drift, worst_at = std::string(names[n]) + " in " + seq.frame_files[k];
      }
    // The mesh goes where the skeleton goes: no joint drifts from the point of the mesh it started on by
    // more than a few percent of the character's height.
    EXPECT_LT(worst, 0.03) << r.folder << ", worst: " << worst_at;
    std::cout << r.folder << ": worst drift of a mesh-carried joint " << worst * 100 << " % of the height (" << worst_at
              << ")\n";
  }
}

TEST(Motion, BoneLengthsHoldOverTheCycleUnlessTheRecipeStretchesThem) {
  for (const Recipe& r : committed_motions()) {
    const std::string dir = data_dir() + "/motions/" + r.folder;
    const nlohmann::json j = read_json(dir + "/joints.json");
    const auto J = truth(j);
    std::vector<std::string> stretched = j["stretched"];
    for (const auto& bone : j["skeleton"]["bones"]) {
      const int a = bone["from"], b = bone["to"];
      const std::string name = j["names"][b];
      double lo = INFINITY, hi = 0;
      for (const auto& f : J) {
        const double len = (f.row(a) - f.row(b)).norm();
        lo = std::min(lo, len), hi = std::max(hi, len);
      }
      const bool stretches = std::find(stretched.begin(), stretched.end(), name) != stretched.end();
      if (stretches)
        EXPECT_GT(hi / lo, 1.05) << r.folder << ": " << name << " was to squash and stretch";
      else
        EXPECT_LT(hi / lo, 1.05) << r.folder << ": " << name;
    }
    EXPECT_EQ(!stretched.empty(), r.recipe == "stretch") << r.folder;
  }
}

TEST(Motion, UnknownGaitOrRecipeIsAnInputError) {
  EXPECT_THROW(make_motion("horse", "trot"), InputError);
  MotionOptions o;
  o.recipe = "wobble";
  EXPECT_THROW(make_motion("horse", "walk", o), InputError);
  EXPECT_THROW(make_motion("unicorn", "walk"), InputError);
}

TEST(Motion, CommandWritesASequenceAndRefusesAnUnknownGait) {
  test::TempDir tmp;
  const auto ok = test::run_cli("motion cat walk --frames 6 --triangles 300 -o " + tmp.file("cat") + " --sheet " +
                                tmp.file("sheet.png"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(read_sequence(tmp.file("cat")).frames.size(), 6u);
  EXPECT_TRUE(fs::exists(tmp.file("sheet.png")));
  const auto bad = test::run_cli("motion cat trot -o " + tmp.file("trot"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown gait"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(tmp.file("trot")));
}
