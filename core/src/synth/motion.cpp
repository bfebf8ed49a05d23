#include "retarget2d/synth/motion.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/image_io.h"
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/io/text_file.h"
#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/gait.h"
#include "retarget2d/synth/skinning.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace retarget2d {
namespace {

// Blending distances tried, as factors of the first, until no triangle inverts in any frame.
constexpr int kWidenings = 12;
// Rounds of local smoothing where triangles fold, before the blend widens everywhere; every kGrowEvery
// rounds the smoothed patch grows by a ring.
constexpr int kLocalRounds = 30, kGrowEvery = 10;
constexpr double kWiden = 1.3;

Eigen::MatrixX2d to_body(const DrawnCharacter& c, const Eigen::MatrixX2d& P) {
  return (P / c.scale).rowwise() + c.origin.transpose();
}
Eigen::MatrixX2d to_pixels(const DrawnCharacter& c, const Eigen::MatrixX2d& Q) {
  return (Q.rowwise() - c.origin.transpose()) * c.scale;
}

} // namespace

Motion make_motion(const std::string& animal, const std::string& gait, const MotionOptions& options) {
  if (options.recipe != "smooth" && options.recipe != "stretch")
    throw InputError("unknown recipe '" + options.recipe + "' (smooth or stretch)");
  if (options.frames < 2) throw InputError("a motion needs at least 2 frames");
  const Anatomy rest = animal_anatomy(animal, 0);
  gait_pose(rest, gait, 0); // an unknown gait fails here, before the meshing
  Motion m;
  m.animal = animal, m.gait = gait, m.recipe = options.recipe;
  m.character = draw_character(rest, options.width);
  MeshOptions mesh_options;
  mesh_options.triangles = options.triangles;
  cv::Mat cut = m.character.image.clone();
  cut.setTo(cv::Scalar(0, 0, 0, 0), leg_cuts(rest, m.character));
  m.mesh = mesh_from_image(Image{cut, true}, animal, mesh_options).mesh;
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  mesh_to_matrices(m.mesh, V, F);
  const Eigen::MatrixX2d B = to_body(m.character, V);

  const bool stretch = options.recipe == "stretch";
  std::vector<Anatomy> poses;
  for (int k = 0; k < options.frames; ++k) {
    const double phase = static_cast<double>(k) / options.frames;
    Pose pose = gait_pose(rest, gait, phase);
    if (stretch) pose.stretch["withers"] = 1 + 0.06 * std::sin(4 * M_PI * phase);
    poses.push_back(posed(rest, pose));
  }
  if (stretch) m.stretched = {"withers"};
  std::vector<std::vector<Affine2>> transforms;
  for (const Anatomy& p : poses) transforms.push_back(segment_transforms(rest, p));

  const std::vector<int> owners = segment_owners(rest, B);
  const int S = static_cast<int>(rest.segments.size());
  const double trunk_r = rest.segments[segment_index(rest, "withers")].r0;
  const Eigen::VectorXd rest_area = signed_areas(V, F);
  std::vector<std::vector<int>> ring(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) ring[F(f, a)].push_back(F(f, b)); // includes the vertex itself
  // Frames from weights W; the vertices of every triangle that inverts in some frame.
  auto skin = [&](const Eigen::MatrixXd& W) {
    std::vector<char> folded(V.rows(), 0);
    m.frames.clear();
    for (const auto& T : transforms) {
      m.frames.push_back(to_pixels(m.character, blend_skinning(B, W, T)));
      const Eigen::VectorXd area = signed_areas(m.frames.back(), F);
      for (Eigen::Index f = 0; f < F.rows(); ++f)
        if (area(f) * rest_area(f) <= 0) folded[F(f, 0)] = folded[F(f, 1)] = folded[F(f, 2)] = 1;
    }
    return folded;
  };
  // Weights blend over sigma; where a triangle still folds (the crotch of two legs, the inside of a
  // sharply bent joint) they are smoothed further there only, over a patch that keeps what it took and
  // grows while the fold stays, so the limbs elsewhere stay firm: one sliver at the end of a leg's cut
  // widened the whole panther's gallop (and the wolf's) to 0.44 of the trunk's radius (0.26 now), its
  // shoulder blades bending from end to end.
  double sigma = (stretch ? 0.1 : 0.2) * trunk_r;
  for (int attempt = 0;; ++attempt, sigma *= kWiden) {
    Eigen::MatrixXd W = diffused_weights(B, F, owners, S, sigma);
    std::vector<char> folded = skin(W);
    std::vector<char> patch(V.rows(), 0);
    for (int round = 0; round < kLocalRounds && std::count(folded.begin(), folded.end(), 1) > 0; ++round) {
      const Eigen::MatrixXd W0 = W;
      const bool grow = round > 0 && round % kGrowEvery == 0;
      std::vector<char> next = patch;
      for (Eigen::Index v = 0; v < V.rows(); ++v)
        for (const int u : ring[v]) next[v] = next[v] || folded[u] || (grow && patch[u]);
      patch.swap(next);
      for (Eigen::Index v = 0; v < V.rows(); ++v) {
        if (!patch[v]) continue;
        W.row(v).setZero();
        for (const int u : ring[v]) W.row(v) += W0.row(u) / static_cast<double>(ring[v].size());
      }
      folded = skin(W);
    }
    if (std::count(folded.begin(), folded.end(), 1) == 0) break;
    if (attempt + 1 == kWidenings)
      throw std::logic_error("make_motion: " + animal + " " + gait + " still folds with the widest blend");
  }
  m.sigma = sigma * m.character.scale;

  for (const Anatomy& p : poses) {
    const auto joints = joint_positions(p);
    Eigen::MatrixX2d J(m.character.node_names.size(), 2);
    for (size_t n = 0; n < m.character.node_names.size(); ++n)
      J.row(static_cast<Eigen::Index>(n)) = m.character.pixel(joints.at(m.character.node_names[n])).transpose();
    m.joints.push_back(J);
  }
  // A joint shows when the parts drawn at it and around it (half its radius away) in the base pose are
  // all segments meeting there.
  const auto rest_joints = joint_positions(rest);
  for (const std::string& name : m.character.node_names) {
    const double r = name == "hip" ? trunk_r : rest.segments[segment_index(rest, name)].r1;
    Eigen::MatrixX2d around(9, 2);
    for (int i = 0; i < 9; ++i) {
      const double t = 2 * M_PI * i / 8, d = i == 8 ? 0 : 0.5 * r;
      around.row(i) = rest_joints.at(name).transpose() + d * Eigen::RowVector2d(std::cos(t), std::sin(t));
    }
    for (const int owner : segment_owners(rest, around)) {
      const auto& s = rest.segments[owner];
      if (s.name != name && s.parent != name) {
        m.hidden.push_back(name);
        break;
      }
    }
  }
  Eigen::MatrixX2d centroids(F.rows(), 2);
  for (Eigen::Index f = 0; f < F.rows(); ++f) centroids.row(f) = (B.row(F(f, 0)) + B.row(F(f, 1)) + B.row(F(f, 2))) / 3;
  for (const int owner : segment_owners(rest, centroids))
    m.face_layers.push_back(static_cast<int>(rest.segments[owner].layer));
  return m;
}

std::string motion_joints_to_json(const Motion& m) {
  nlohmann::json frames = nlohmann::json::array();
  for (size_t k = 0; k < m.joints.size(); ++k) {
    nlohmann::json nodes = nlohmann::json::array();
    for (Eigen::Index n = 0; n < m.joints[k].rows(); ++n) nodes.push_back({m.joints[k](n, 0), m.joints[k](n, 1)});
    char file[32];
    std::snprintf(file, sizeof file, "frame_%04zu.obj", k + 1);
    frames.push_back({{"file", file}, {"nodes", nodes}});
  }
  return nlohmann::json{{"format", "retarget2d.motion-joints/1"},
                        {"animal", m.animal},
                        {"gait", m.gait},
                        {"recipe", m.recipe},
                        {"names", m.character.node_names},
                        {"stretched", m.stretched},
                        {"hidden", m.hidden},
                        {"skeleton", nlohmann::json::parse(skeleton_to_json(m.character.skeleton))},
                        {"frames", frames}}
      .dump(1);
}

void write_motion(const Motion& m, const std::string& dir) {
  write_sequence(dir, m.mesh, m.frames);
  write_image(m.character.image, dir + "/image.png");
  write_skeleton(m.character.skeleton, dir + "/skeleton.json");
  write_text(motion_joints_to_json(m), dir + "/joints.json");
}

} // namespace retarget2d
