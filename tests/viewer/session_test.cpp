// The viewer's state, session and overlay, headless: what the panels' dirty flags make the session do, and
// what a frame draws.
#include "scene.h"
#include "session.h"

#include "retarget2d/error.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

using namespace retarget2d;
using namespace retarget2d::viewer;

namespace {

const std::string kData = RETARGET2D_SOURCE_DIR "/data/";

// One session for the suite: building it matches and factorises (about a second).
Session& horse_onto_camel() {
  static Session s(kData + "motions/horse-gallop", kData + "characters/camel/image.png");
  return s;
}

} // namespace

// The frame is solved when it changes or a dirty flag is raised, not otherwise; the flags are cleared.
TEST(ViewerSession, SolvesOnlyWhatChanged) {
  Session& s = horse_onto_camel();
  ViewState state = s.view_state();
  EXPECT_FALSE(state.paper || state.feet);
  EXPECT_EQ(state.beta, Beta::One);
  state.frame = 3;
  EXPECT_TRUE(s.update(state));
  EXPECT_EQ(s.shown_frame(), 3);
  EXPECT_FALSE(s.update(state)); // nothing changed: no solve
  state.frame = 4;
  EXPECT_TRUE(s.update(state));
  EXPECT_EQ(s.shown().V.rows(), s.retargeter().target().n_vertices());
  const Eigen::MatrixX2d one = s.shown().V;

  state.beta = Beta::Number, state.beta_value = 2, state.beta_dirty = true; // wider across every bone
  EXPECT_TRUE(s.update(state));
  EXPECT_FALSE(state.beta_dirty);
  EXPECT_GT((s.shown().V - one).rowwise().norm().maxCoeff(), 1.0);
  state.beta = Beta::One, state.beta_dirty = true;
  EXPECT_TRUE(s.update(state));
  EXPECT_LT((s.shown().V - one).rowwise().norm().maxCoeff(), 1e-6); // back to the same solve

  // The paper's matcher picks its pairs by the weights (the default one by the body plan): moving them
  // moves the target.
  state.paper = true, state.match_dirty = true;
  EXPECT_TRUE(s.update(state));
  EXPECT_FALSE(state.match_dirty);
  EXPECT_EQ(s.retargeter().match().matcher, "paper");
  EXPECT_TRUE(s.view_state().paper); // the state a new view starts from follows the retargeter
  EXPECT_TRUE(s.message().empty());
  const Eigen::MatrixX2d paper = s.shown().V;
  state.eta = 1.0f, state.gamma = 0.0f, state.match_dirty = true;
  EXPECT_TRUE(s.update(state));
  EXPECT_GE(s.retargeter().match().pairs.size(), 3u);
  EXPECT_GT((s.shown().V - paper).rowwise().norm().maxCoeff(), 1.0);
  state = ViewState{}, state.frame = 4, state.match_dirty = true; // back to the default matcher
  EXPECT_TRUE(s.update(state));
  EXPECT_EQ(s.retargeter().match().matcher, "default");
  EXPECT_LT((s.shown().V - one).rowwise().norm().maxCoeff(), 1e-6);

  state.frame = 10000; // past the end: the last frame
  EXPECT_TRUE(s.update(state));
  EXPECT_EQ(state.frame, s.retargeter().frames() - 1);
}

// The overlay: both skeletons' bones, a line per matched pair, a mark per node; each part toggles.
TEST(ViewerSession, OverlayDrawsSkeletonsCorrespondencesAndLabels) {
  Session& s = horse_onto_camel();
  ViewState state;
  s.update(state);
  const Retargeter& rt = s.retargeter();
  const Skeleton &ref = rt.joints().corrected.skeleton, &target = rt.transfer_skeleton();
  const Placement left{{1, 1}, {0, 0}}, right{{0.5f, 0.5f}, {1000, 0}};
  const SceneOverlay all = scene_overlay(s, state, left, right);
  const size_t bones = 2 * (ref.bones.size() + target.bones.size());
  ASSERT_GT(all.lines.size(), bones);
  EXPECT_LE(all.lines.size() - bones, 2 * rt.match().pairs.size());
  EXPECT_GE(all.lines.size() - bones, 2 * 3u);
  EXPECT_EQ(all.nodes.size(), ref.nodes.size() + target.nodes.size());
  // The target's marks sit where the transfer chained its nodes, placed on the right.
  const glm::vec2 first = all.nodes[0].at;
  EXPECT_NEAR(first.x, 0.5 * s.shown().nodes(0, 0) + 1000, 1e-3);
  EXPECT_NEAR(first.y, 0.5 * s.shown().nodes(0, 1), 1e-3);

  state.matches = false;
  EXPECT_EQ(scene_overlay(s, state, left, right).lines.size(), bones);
  state.skeletons = false;
  EXPECT_TRUE(scene_overlay(s, state, left, right).lines.empty());
  state.labels = false;
  EXPECT_TRUE(scene_overlay(s, state, left, right).nodes.empty());
  state = ViewState{};
  state.reference = false; // the target alone: its bones and marks, no correspondences
  const SceneOverlay alone = scene_overlay(s, state, left, right);
  EXPECT_EQ(alone.lines.size(), 2 * target.bones.size());
  EXPECT_EQ(alone.nodes.size(), target.nodes.size());

  // Zoomed in, each character keeps to its box: the target's marks and bones in the box's left half only.
  Placement half = right;
  const glm::vec2 middle = half.at(s.shown().nodes.col(0).mean(), s.shown().nodes.col(1).mean());
  half.box = {-1e30f, -1e30f, middle.x, 1e30f};
  const SceneOverlay clipped = scene_overlay(s, state, left, half);
  EXPECT_GT(clipped.nodes.size(), 0u);
  EXPECT_LT(clipped.nodes.size(), target.nodes.size());
  EXPECT_GT(clipped.lines.size(), 0u);
  for (const auto& n : clipped.nodes) EXPECT_LE(n.at.x, middle.x);
  for (const auto& v : clipped.lines) EXPECT_LE(v.position.x, middle.x + 1e-3f);
}

// The reference's parts picture: its texture's frame, each part in its own colour, transparent off the mesh.
TEST(ViewerSession, DrawsTheReferencesParts) {
  Session& s = horse_onto_camel();
  const cv::Mat& parts = s.reference_parts();
  ASSERT_EQ(parts.size(), s.reference_texture().size());
  ASSERT_EQ(parts.type(), CV_8UC4);
  std::map<uint32_t, int> colours; // opaque pixels per colour
  int opaque = 0;
  for (int y = 0; y < parts.rows; ++y)
    for (int x = 0; x < parts.cols; ++x) {
      const cv::Vec4b p = parts.at<cv::Vec4b>(y, x);
      if (p[3] < 255) continue;
      ++opaque;
      ++colours[static_cast<uint32_t>(p[0]) << 16 | static_cast<uint32_t>(p[1]) << 8 | p[2]];
    }
  // A colour per part, each over a part's area (blended edges are a few pixels of each of their colours).
  int large = 0;
  for (const auto& [colour, pixels] : colours) large += pixels >= 100;
  const int parts_found = s.retargeter().joints().parts.maxCoeff() + 1;
  EXPECT_GE(large, parts_found - 3) << parts_found << " parts"; // the smallest may be under 100 pixels
  // As much of the picture is opaque as the base pose covers (within its anti-aliased edge).
  const cv::Mat mask = mesh_mask(s.retargeter().reference().base);
  EXPECT_NEAR(opaque, cv::countNonZero(mask), 0.05 * cv::countNonZero(mask));
}

// Export writes the run with the current settings, as `retarget2d run` does, and says where it went.
TEST(ViewerSession, ExportsEveryFrame) {
  Session& s = horse_onto_camel();
  test::TempDir tmp;
  ViewState state = s.view_state();
  state.export_dir = text_field<512>(tmp.file("camel"));
  state.export_formats = text_field<64>("obj");
  state.export_dirty = true;
  s.update(state);
  EXPECT_FALSE(state.export_dirty);
  EXPECT_FALSE(s.message_is_error()) << s.message();
  EXPECT_NE(s.message().find("wrote 24 frames to " + tmp.file("camel")), std::string::npos) << s.message();
  EXPECT_TRUE(std::filesystem::exists(tmp.file("camel/mesh/frame_0024.obj")));
  EXPECT_FALSE(std::filesystem::exists(tmp.file("camel/animation.mp4"))); // only what was asked for
  state.export_dir = text_field<512>(tmp.file("no/such/camel"));
  state.export_dirty = true;
  s.update(state);
  EXPECT_TRUE(s.message_is_error());
  EXPECT_NE(s.message().find("its folder does not exist"), std::string::npos) << s.message();
  state.export_dir = text_field<512>(tmp.file("wrong")), state.export_formats = text_field<64>("avi");
  state.export_dirty = true;
  s.update(state);
  EXPECT_TRUE(s.message_is_error());
  EXPECT_FALSE(std::filesystem::exists(tmp.file("wrong")));
}

TEST(ViewerSession, BadInputNamesTheFile) {
  try {
    Session s("/nonexistent/sequence", kData + "characters/camel/image.png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/sequence"), std::string::npos) << e.what();
  }
  try {
    Session s(kData + "motions/horse-gallop", "/nonexistent/camel.png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/camel.png"), std::string::npos) << e.what();
  }
  try {
    Session s(kData + "motions/horse-gallop", kData + "characters/camel/image.png", 2000, "/nonexistent/horse.png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/horse.png"), std::string::npos) << e.what();
  }
}
