#include "retarget2d/error.h"
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/motion/motion_joints.h"
#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/parts_overlay.h"
#include "retarget2d/synth/motion.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace retarget2d;

namespace {

const std::string kMotions = std::string(RETARGET2D_SOURCE_DIR) + "/data/motions/";

// A motion's ground truth (joints.json): every joint in the base pose and in each frame.
struct Truth {
  std::vector<std::string> names;
  std::vector<Eigen::Vector2d> base;
  std::vector<std::vector<Eigen::Vector2d>> frames;
  std::vector<int> bending; // joints that bend by 10 degrees or more over the motion and are drawn
  std::vector<std::pair<int, int>> bones;
  std::vector<int> limb; // per joint: the first joint of the limb it is on (leaving the hip or the withers), -1 trunk
};

Truth truth(const std::string& dir) {
  nlohmann::json j;
  std::ifstream(dir + "/joints.json") >> j;
  Truth t;
  t.names = j["names"].get<std::vector<std::string>>();
  const std::set<std::string> hidden = j["hidden"].get<std::set<std::string>>();
  for (const auto& n : j["skeleton"]["nodes"]) t.base.emplace_back(n["x"].get<double>(), n["y"].get<double>());
  for (const auto& f : j["frames"]) {
    t.frames.emplace_back();
    for (const auto& p : f["nodes"]) t.frames.back().emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  std::vector<std::vector<int>> next(t.base.size());
  for (const auto& b : j["skeleton"]["bones"]) {
    t.bones.emplace_back(b["from"].get<int>(), b["to"].get<int>());
    next[b["from"].get<size_t>()].push_back(b["to"].get<int>());
    next[b["to"].get<size_t>()].push_back(b["from"].get<int>());
  }
  // Limbs: what hangs off the trunk's two ends, each of the hip's and the withers' other bones.
  t.limb.assign(t.base.size(), -1);
  std::vector<bool> trunk(t.base.size(), false);
  for (size_t n = 0; n < t.base.size(); ++n) trunk[n] = t.names[n] == "hip" || t.names[n] == "withers";
  for (size_t r = 0; r < t.base.size(); ++r) {
    if (!trunk[r]) continue;
    for (const int first : next[r]) {
      if (trunk[static_cast<size_t>(first)]) continue;
      std::vector<int> stack{first};
      t.limb[static_cast<size_t>(first)] = first;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        for (const int v : next[static_cast<size_t>(u)])
          if (t.limb[static_cast<size_t>(v)] < 0 && !trunk[static_cast<size_t>(v)])
            t.limb[static_cast<size_t>(v)] = first, stack.push_back(v);
      }
    }
  }
  for (size_t n = 0; n < t.base.size(); ++n) {
    if (next[n].size() < 2 || hidden.count(t.names[n])) continue;
    // The angle between the joint's first two bones, relative to the first frame's (a straight joint's
    // angle is near 180 degrees and would wrap).
    double lo = 0, hi = 0, first = 0;
    for (size_t k = 0; k < t.frames.size(); ++k) {
      const auto& f = t.frames[k];
      const Eigen::Vector2d a = f[static_cast<size_t>(next[n][0])] - f[n],
                            b = f[static_cast<size_t>(next[n][1])] - f[n];
      const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)) * 180 / M_PI;
      if (k == 0) first = angle;
      const double turn = std::remainder(angle - first, 360.0);
      lo = std::min(lo, turn), hi = std::max(hi, turn);
    }
    if (hi - lo >= 10) t.bending.push_back(static_cast<int>(n));
  }
  return t;
}

double height(const Sequence& s) {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
  mesh_to_matrices(s.base, V, F);
  return V.col(1).maxCoeff() - V.col(1).minCoeff();
}

// The corrected node nearest to p, and its distance.
std::pair<int, double> nearest(const Skeleton& s, const Eigen::Vector2d& p) {
  std::pair<int, double> best{-1, INFINITY};
  for (size_t n = 0; n < s.nodes.size(); ++n) {
    const double d = (Eigen::Vector2d(s.nodes[n].x, s.nodes[n].y) - p).norm();
    if (d < best.second) best = {static_cast<int>(n), d};
  }
  return best;
}

// The measure on one motion: its bending ground-truth joints with a corrected node within 4 % of
// the height (each followed through the frames), and the spurious nodes, per limb.
struct Score {
  int bending = 0, found = 0, spurious = 0;
  bool crowded = false; // a limb with more than one spurious node
};

Score judge(const std::string& dir, const std::string& name) {
  const Sequence s = read_sequence(dir);
  const Truth t = truth(dir);
  const MotionJoints m = motion_joints(s);
  const double h = height(s);
  Score out;
  out.bending = static_cast<int>(t.bending.size());
  std::string missed;
  for (const int j : t.bending) {
    const auto [n, d] = nearest(m.corrected.skeleton, t.base[static_cast<size_t>(j)]);
    if (d > 0.04 * h) {
      missed += " " + t.names[static_cast<size_t>(j)] + "(" + std::to_string(static_cast<int>(100 * d / h)) + "%)";
      continue;
    }
    ++out.found;
    double error = 0;
    for (size_t f = 0; f < s.frames.size(); ++f)
      error += (m.tracks[f].row(n).transpose() - t.frames[f][static_cast<size_t>(j)]).norm() / s.frames.size();
    EXPECT_LT(error, 0.05 * h) << name << " " << t.names[static_cast<size_t>(j)] << " is not followed";
  }
  // Spurious: junction and connection nodes far from every ground-truth joint, each on the limb of the
  // ground-truth bone nearest to it.
  std::map<int, int> per_limb;
  for (const auto& node : m.corrected.skeleton.nodes) {
    const Eigen::Vector2d q(node.x, node.y);
    bool near = false;
    for (const auto& p : t.base) near = near || (q - p).norm() < 0.04 * h;
    if (node.label == 'E' || near) continue;
    double best = INFINITY;
    int limb = -1;
    for (const auto& [a, b] : t.bones) {
      const Eigen::Vector2d u = t.base[static_cast<size_t>(a)], d = t.base[static_cast<size_t>(b)] - u;
      const double d2 = (u + std::clamp((q - u).dot(d) / d.squaredNorm(), 0.0, 1.0) * d - q).norm();
      if (d2 < best) best = d2, limb = std::max(t.limb[static_cast<size_t>(a)], t.limb[static_cast<size_t>(b)]);
    }
    ++out.spurious, ++per_limb[limb];
  }
  std::string crowded;
  for (const auto& [limb, count] : per_limb)
    if (count > 1)
      crowded += " " + (limb < 0 ? std::string("trunk") : t.names[static_cast<size_t>(limb)]) + "(" +
                 std::to_string(count) + ")";
  out.crowded = !crowded.empty();
  std::cout << name << ": bending joints found " << out.found << "/" << out.bending << ", spurious nodes "
            << out.spurious << (crowded.empty() ? "" : ", more than one on:") << crowded << ", parts "
            << m.parts.maxCoeff() + 1 << (missed.empty() ? "" : "; missed:") << missed << "\n";
  return out;
}

} // namespace

// The measure on the project's own motions: every ground-truth joint that bends has a corrected
// node within 4 % of the height, no more than one spurious node per limb, and the node follows its joint.
TEST(MotionJoints, TheProjectsMotionsFindTheirBendingJoints) {
  int bending = 0, found = 0, crowded_limbs = 0;
  for (const std::string name : {"horse-walk", "horse-gallop", "panther-walk", "panther-gallop", "camel-walk",
                                 "camel-gallop", "cat-walk", "cat-gallop"}) {
    const Score score = judge(kMotions + name, name);
    EXPECT_LE(score.spurious, 6) << name;
    bending += score.bending, found += score.found, crowded_limbs += score.crowded;
  }
  std::cout << "bending joints found " << found << "/" << bending << ", limbs with more than one spurious node "
            << crowded_limbs << "\n";
  // The issue asks for all. Measured: 90/90 (89 before a bone slipping from a joint's part into one moving
  // with its other crossed it: the cat walk's near stifle beside its merged hind legs; 88 before the
  // generator kept the panther gallop's blend local: its near shoulder; 86 before a joint read twice
  // across a seam was taken once, at the reads' mean: the gallops' hips; 84 before bends along a bone got
  // a node, 77 before the hinged parts; 80/94 while the bend was read without unwrapping: the walks'
  // fetlocks, 9 degrees, counted as 358).
  EXPECT_EQ(found, bending);
  // The issue asks for none. Measured: none since a loose node within 1.5 radii of a joint reads that
  // joint's bend (one before, the cat gallop's tail: a kink 10 % from its root beside its root's joint,
  // 5 %); three limbs before still connection nodes were dropped (the tails of the panther walk, the cat
  // walk and the cat gallop).
  EXPECT_EQ(crowded_limbs, 0);
}

// The same measure on the generator's other animals, which no default was chosen on: how far the joints
// stage holds on motions it has not seen.
TEST(MotionJoints, TheGeneratorsOtherAnimalsFindTheirBendingJoints) {
  const test::TempDir tmp;
  int bending = 0, found = 0, crowded_limbs = 0; // crowded_limbs: motions with a crowded limb
  for (const std::string animal : {"goat", "deer", "lion", "wolf"})
    for (const std::string gait : {"walk", "gallop"}) {
      const std::string name = animal + "-" + gait;
      std::filesystem::create_directories(tmp.file(name));
      write_motion(make_motion(animal, gait), tmp.file(name));
      const Score score = judge(tmp.file(name), name);
      EXPECT_LE(score.spurious, 10) << name;
      bending += score.bending, found += score.found, crowded_limbs += score.crowded;
    }
  std::cout << "other animals: bending joints found " << found << "/" << bending
            << ", limbs with more than one spurious node " << crowded_limbs << "\n";
  // Measured: 79/86 (78 before the generator kept the wolf gallop's blend local: its near shoulder; 77
  // before the hip's reads were pooled: its hip); the misses are the lion's near shoulders (both gaits),
  // the wolf's bushy tail, joints of a far leg whose skeleton merges with the near one (the goat walk's far
  // hock, the deer walk's far knee) and the goat walk's near elbow. Motions with a crowded limb: 2 (the
  // lion's and the wolf's gallops, their tails); spurious nodes at most 6 (the wolf gallop).
  EXPECT_GE(found, 0.85 * bending);
  EXPECT_LE(crowded_limbs, 3);
}

TEST(MotionJoints, TheJointsDoNotDependOnHowTheMotionWasMade) {
  const Sequence smooth = read_sequence(kMotions + "horse-gallop");
  const Sequence stretch = read_sequence(kMotions + "horse-gallop-stretch");
  Sequence halved = smooth;
  halved.frames.clear();
  for (size_t f = 0; f < smooth.frames.size(); f += 2) halved.frames.push_back(smooth.frames[f]);
  const Truth t = truth(kMotions + "horse-gallop");
  const double h = height(smooth);
  const MotionJoints a = motion_joints(smooth), b = motion_joints(stretch), c = motion_joints(halved);
  for (const int j : t.bending) {
    const Eigen::Vector2d p = t.base[static_cast<size_t>(j)];
    const double da = nearest(a.corrected.skeleton, p).second, db = nearest(b.corrected.skeleton, p).second,
                 dc = nearest(c.corrected.skeleton, p).second;
    const std::string& name = t.names[static_cast<size_t>(j)];
    EXPECT_EQ(da <= 0.04 * h, db <= 0.04 * h) << name << ": the stretch recipe finds it differently";
    EXPECT_EQ(da <= 0.04 * h, dc <= 0.04 * h) << name << ": every second frame finds it differently";
  }
}

TEST(MotionJoints, TheCommittedPictureOfTheHorseGallopsJointsIsCurrent) {
  const Sequence s = read_sequence(kMotions + "horse-gallop");
  const MotionJoints m = motion_joints(s);
  const cv::Mat drawn = parts_overlay(s.base, m.parts, m.borders, m.corrected.skeleton);
  const cv::Mat committed = cv::imread(std::string(RETARGET2D_SOURCE_DIR) + "/data/pictures/joints-horse-gallop.png");
  ASSERT_EQ(committed.size(), drawn.size()) << "run scripts/regenerate-data";
  EXPECT_EQ(cv::norm(committed, drawn, cv::NORM_INF), 0) << "run scripts/regenerate-data";
}

TEST(MotionJoints, RealSequences) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const Sequence horse = read_sequence(data + "/motion/sumner_gallop_2d/horse");
  const MotionJoints m = motion_joints(horse);
  const int parts = m.parts.maxCoeff() + 1;
  std::cout << "sumner horse gallop: " << parts << " parts\n";
  EXPECT_GE(parts, 10);
  EXPECT_LE(parts, 25);
  // Every leg is cut: each foot's branch, from its end up to the first junction, has at least two nodes
  // between (knee or hock, and fetlock).
  const Skeleton& s = m.corrected.skeleton;
  const double h = height(horse);
  double bottom = -INFINITY;
  for (const auto& n : s.nodes) bottom = std::max(bottom, n.y);
  int feet = 0;
  for (const auto& n : s.nodes) {
    if (n.label != 'E' || n.y < bottom - 0.3 * h) continue;
    ++feet;
    int at = n.id, from = -1, between = 0;
    for (int guard = 0; guard < 100; ++guard) {
      int next = -1;
      for (const int i : bones_at(s, at)) {
        const int o = s.bones[static_cast<size_t>(i)].from == at ? s.bones[static_cast<size_t>(i)].to
                                                                 : s.bones[static_cast<size_t>(i)].from;
        if (o != from) next = o;
      }
      if (next < 0 || node(s, next).label == 'A') break;
      from = at, at = next, ++between;
    }
    EXPECT_GE(between, 2) << "the leg ending at (" << n.x << ", " << n.y << ")";
  }
  EXPECT_EQ(feet, 4);

  // The overlays cannot be committed (research-only data): they go where RETARGET2D_ARTIFACTS points.
  std::vector<cv::Mat> overlays{parts_overlay(horse.base, m.parts, m.borders, s, 900)};
  std::vector<std::string> captions{"sumner horse gallop"};

  // The cat's key poses 4 (rolled on its back) and 7 (curled up asleep) fold more than a 2D mesh can follow.
  const Sequence cat = read_sequence(data + "/motion/sumner_cat_lion_2d/cat");
  const MotionJoints k = motion_joints(cat);
  for (size_t f = 0; f < cat.frames.size(); ++f) {
    const bool unfollowable =
        cat.frame_files[f].find("04") != std::string::npos || cat.frame_files[f].find("07") != std::string::npos;
    EXPECT_EQ(k.distance.frame_used[f], !unfollowable) << cat.frame_files[f];
  }
  overlays.push_back(parts_overlay(cat.base, k.parts, k.borders, k.corrected.skeleton, 900));
  captions.push_back("sumner cat poses");
  const Sequence walk = read_sequence(data + "/motion/walking_cat_2d");
  const MotionJoints w = motion_joints(walk);
  std::cout << "walking cat: " << w.parts.maxCoeff() + 1 << " parts; cat poses: " << k.parts.maxCoeff() + 1 << "\n";
  EXPECT_GE(w.parts.maxCoeff() + 1, 10);
  EXPECT_LE(w.parts.maxCoeff() + 1, 40);
  overlays.push_back(parts_overlay(walk.base, w.parts, w.borders, w.corrected.skeleton, 900));
  captions.push_back("walking cat");
  if (const char* dir = std::getenv("RETARGET2D_ARTIFACTS"))
    cv::imwrite(std::string(dir) + "/joints-real.png", contact_sheet(overlays, captions, 3, 600));
}
