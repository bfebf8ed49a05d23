#include "retarget2d/error.h"
#include "retarget2d/io/mesh_io.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/mesh/mesh_mask.h"
#include "retarget2d/render/contact_sheet.h"
#include "retarget2d/render/skeleton_overlay.h"
#include "retarget2d/skeleton/skeleton_from_file.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/synth/sheets.h"
#include "support/match_score.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <iostream>
#include <map>
#include <set>

using namespace retarget2d;

namespace {

cv::Mat alpha_mask(const cv::Mat& bgra) {
  cv::Mat a;
  cv::extractChannel(bgra, a, 3);
  return a > 127;
}

// What the program reads off a drawing with an alpha channel: the alpha as the foreground's coverage.
cv::Mat coverage(const cv::Mat& bgra) {
  cv::Mat a;
  cv::extractChannel(bgra, a, 3);
  return a;
}

// Ground-truth ends matched by E nodes: how many ends have an E within `tol`, and how many E nodes lie
// within 2 tol of some end.
struct EndScore {
  int ends = 0, found = 0, e = 0, near = 0;
  void add(const EndScore& o) { ends += o.ends, found += o.found, e += o.e, near += o.near; }
  double recall() const { return ends ? static_cast<double>(found) / ends : 1; }
  double precision() const { return e ? static_cast<double>(near) / e : 1; }
};

EndScore score_ends(const Skeleton& s, const std::vector<Eigen::Vector2d>& ends, double tol) {
  EndScore r;
  r.ends = static_cast<int>(ends.size());
  for (const auto& g : ends) {
    bool hit = false;
    for (const auto& n : s.nodes) hit = hit || (n.label == 'E' && (Eigen::Vector2d(n.x, n.y) - g).norm() < tol);
    r.found += hit;
  }
  for (const auto& n : s.nodes) {
    if (n.label != 'E') continue;
    ++r.e;
    bool near = false;
    for (const auto& g : ends) near = near || (Eigen::Vector2d(n.x, n.y) - g).norm() < 2 * tol;
    r.near += near;
  }
  return r;
}

// The tips of a drawn character that stick out of its silhouette.
std::vector<Eigen::Vector2d> visible_ends(const DrawnCharacter& c) {
  std::vector<Eigen::Vector2d> ends{c.head_tip, c.tail_tip};
  ends.insert(ends.end(), c.front_hooves.begin(), c.front_hooves.end());
  ends.insert(ends.end(), c.hind_hooves.begin(), c.hind_hooves.end());
  for (const auto& [name, p] : c.extras)
    if (std::find(c.hidden.begin(), c.hidden.end(), name) == c.hidden.end()) ends.push_back(p);
  return ends;
}

std::string counts(const Skeleton& s) {
  int a = 0, c = 0, e = 0;
  for (const auto& n : s.nodes) ++(n.label == 'A' ? a : n.label == 'C' ? c : e);
  return "A" + std::to_string(a) + " C" + std::to_string(c) + " E" + std::to_string(e);
}

} // namespace

TEST(SkeletonFromMask, EndNodesMeetTheCastsGroundTruthEnds) {
  EndScore cast, seeds;
  for (const std::string& animal : animal_names())
    for (unsigned seed = 0; seed < 4; ++seed) {
      const DrawnCharacter c = draw_character(animal_anatomy(animal, seed), 800);
      const Skeleton s = skeleton_from_mask(coverage(c.image));
      const EndScore r = score_ends(s, visible_ends(c), 0.05 * c.image.rows);
      (seed == 0 ? cast : seeds).add(r);
      if (seed == 0) std::cout << animal << ": " << counts(s) << ", ends " << r.found << "/" << r.ends << "\n";
    }
  std::cout << "cast: ends found " << cast.found << "/" << cast.ends << ", E near an end " << cast.near << "/" << cast.e
            << "; seeds 1-3: " << seeds.found << "/" << seeds.ends << ", " << seeds.near << "/" << seeds.e << "\n";
  // Measured 62/62 and 62/62 for the cast, 166/187 and 165/171 for seeds 1 to 3 (see the README). The
  // issue asks for every end of the cast.
  EXPECT_GE(cast.recall(), 0.95);
  EXPECT_GE(cast.precision(), 0.95);
  EXPECT_GE(seeds.recall(), 0.78);
  EXPECT_GE(seeds.precision(), 0.74);
}

// A cat galloping with a hind paw against a forepaw (seed 11): the two legs close a hole, and the skeleton
// looped round it through the contact, losing the hind paw's end. The hole is cut open where the paws
// meet: every foot ends in an E node, and the skeleton is a tree.
TEST(SkeletonFromMask, LimbsThatTouchKeepTheirOwnEnds) {
  const DrawnCharacter c = draw_character(animal_anatomy("cat", 11), 800);
  const Skeleton s = skeleton_from_mask(coverage(c.image));
  std::vector<Eigen::Vector2d> feet = c.front_hooves;
  feet.insert(feet.end(), c.hind_hooves.begin(), c.hind_hooves.end());
  const double height = cv::boundingRect(alpha_mask(c.image)).height;
  const EndScore e = score_ends(s, feet, 0.05 * height);
  std::cout << "cat seed 11: feet ending in an E node " << e.found << "/" << e.ends << ", " << s.nodes.size()
            << " nodes, " << s.bones.size() << " bones\n";
  EXPECT_EQ(e.found, e.ends);
  EXPECT_EQ(s.bones.size() + 1, s.nodes.size()) << "the skeleton loops";
}

TEST(SkeletonFromMask, LegsComeOutAsBranchesWithAConnectionNodeAtTheKnee) {
  int legs = 0, with_knee = 0, cast_legs = 0, cast_knees = 0;
  for (const std::string& animal : animal_names())
    for (unsigned seed = 0; seed < 4; ++seed) {
      const DrawnCharacter c = draw_character(animal_anatomy(animal, seed), 800);
      const Skeleton s = skeleton_from_mask(coverage(c.image));
      std::vector<Eigen::Vector2d> feet = c.front_hooves;
      feet.insert(feet.end(), c.hind_hooves.begin(), c.hind_hooves.end());
      for (const auto& foot : feet) {
        // The E node at the foot, then up the leg to the first junction, counting connection nodes.
        int at = -1;
        double best = 0.05 * c.image.rows;
        for (const auto& n : s.nodes)
          if (n.label == 'E' && (Eigen::Vector2d(n.x, n.y) - foot).norm() < best)
            best = (Eigen::Vector2d(n.x, n.y) - foot).norm(), at = n.id;
        if (at < 0) continue;
        ++legs;
        int prev = -1, knees = 0;
        for (int step = 0; step < 64; ++step) {
          int next = -1;
          for (const int b : bones_at(s, at)) {
            const int other = s.bones[b].from == at ? s.bones[b].to : s.bones[b].from;
            if (other != prev) next = other;
          }
          if (next < 0) break;
          prev = at, at = next;
          if (node(s, at).label != 'C') break;
          ++knees;
        }
        with_knee += knees > 0;
        if (seed == 0) ++cast_legs, cast_knees += knees > 0;
      }
    }
  std::cout << "legs with a connection node below their junction: " << with_knee << "/" << legs << " (the cast "
            << cast_knees << "/" << cast_legs << ")\n";
  // Measured 109/119 and the cast 32/32: bends (hocks) and thickness kinks (the knees of straight legs).
  EXPECT_GE(static_cast<double>(with_knee) / legs, 0.75);
  EXPECT_EQ(cast_knees, cast_legs);
}

TEST(SkeletonFromMask, TheCommittedPictureOfTheCastsSkeletonsIsCurrent) {
  const cv::Mat sheet = cv::imread(std::string(RETARGET2D_SOURCE_DIR) + "/data/pictures/cast-skeletons.png");
  const cv::Mat drawn = cast_sheet(1, true);
  ASSERT_EQ(sheet.size(), drawn.size()) << "run scripts/regenerate-data";
  EXPECT_EQ(cv::norm(sheet, drawn, cv::NORM_INF), 0) << "run scripts/regenerate-data";
}

TEST(SkeletonFromMask, NodesCarryThicknessAndBonesFollowTheShape) {
  const DrawnCharacter c = draw_character(animal_anatomy("horse"), 1000);
  const cv::Mat mask = alpha_mask(c.image);
  const Skeleton s = skeleton_from_mask(mask);
  ASSERT_FALSE(s.bones.empty());
  // Within the shape, up to the pixel the working resolution rounds the outline to.
  cv::Mat near;
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  for (const auto& b : s.bones) {
    EXPECT_EQ(b.radius.size(), b.path.rows());
    EXPECT_GT(bone_length(b), 0);
    for (Eigen::Index i = 0; i < b.path.rows(); ++i) {
      const int x = static_cast<int>(b.path(i, 0)), y = static_cast<int>(b.path(i, 1));
      ASSERT_TRUE(x >= 0 && y >= 0 && x < mask.cols && y < mask.rows);
      EXPECT_GT(near.at<uchar>(y, x), 0) << "bone " << b.id << " leaves the shape";
    }
  }
  for (const auto& n : s.nodes) EXPECT_GT(n.radius, 0) << "node " << n.id;
}

// Whether `x` (drawn `wx` pixels wide) is the graph `y` (drawn `wy` wide): every node of x taken to the
// nearest node of y with its label, in units of the drawings' widths, the map one to one, and x's bones
// taken onto exactly y's.
bool same_graph(const Skeleton& x, double wx, const Skeleton& y, double wy) {
  if (x.nodes.size() != y.nodes.size() || x.bones.size() != y.bones.size()) return false;
  std::map<int, int> onto;
  for (const auto& n : x.nodes) {
    double best = INFINITY;
    for (const auto& m : y.nodes) {
      const double d = std::hypot(m.x / wy - n.x / wx, m.y / wy - n.y / wx);
      if (m.label == n.label && d < best) best = d, onto[n.id] = m.id;
    }
    if (!onto.count(n.id)) return false;
  }
  std::set<int> image;
  for (const auto& [from, to] : onto) image.insert(to);
  std::set<std::pair<int, int>> bx, by;
  for (const auto& b : x.bones) bx.insert(std::minmax(onto[b.from], onto[b.to]));
  for (const auto& b : y.bones) by.insert(std::minmax(b.from, b.to));
  return image.size() == y.nodes.size() && bx == by;
}

// Measured: all 8 (5 before knees on upper limb bones went by length and paired legs decided together).
TEST(SkeletonFromMask, HalfAndDoubleResolutionGiveTheSameGraph) {
  for (const std::string& animal : animal_names()) {
    std::vector<Skeleton> s;
    const std::vector<int> widths{500, 1000, 2000};
    for (const int width : widths)
      s.push_back(skeleton_from_mask(coverage(draw_character(animal_anatomy(animal), width).image)));
    std::cout << animal << ": " << counts(s[0]) << " | " << counts(s[1]) << " | " << counts(s[2]) << "\n";
    EXPECT_TRUE(same_graph(s[0], widths[0], s[1], widths[1])) << animal << " at half size";
    EXPECT_TRUE(same_graph(s[2], widths[2], s[1], widths[1])) << animal << " at double size";
  }
}

TEST(SkeletonFromMask, AMirroredOrTurnedDrawingGetsItsSkeletonMirroredOrTurned) {
  // Node positions in pixel-corner coordinates: mirroring a w-wide raster maps x to w - x.
  double worst = 0;
  int same = 0;
  for (const std::string& animal : animal_names()) {
    const cv::Mat a = coverage(draw_character(animal_anatomy(animal), 800).image);
    const Skeleton s = skeleton_from_mask(a);
    const double w = a.cols, h = a.rows;
    for (int k = 0; k < 3; ++k) {
      cv::Mat t;
      if (k == 0) cv::flip(a, t, 1);
      if (k == 1) cv::rotate(a, t, cv::ROTATE_90_CLOCKWISE);
      if (k == 2) cv::rotate(a, t, cv::ROTATE_180);
      const Skeleton u = skeleton_from_mask(t);
      bool labels = s.nodes.size() == u.nodes.size() && s.bones.size() == u.bones.size();
      for (const auto& n : s.nodes) {
        const Eigen::Vector2d p = k == 0   ? Eigen::Vector2d(w - n.x, n.y)
                                  : k == 1 ? Eigen::Vector2d(h - n.y, n.x)
                                           : Eigen::Vector2d(w - n.x, h - n.y);
        const Skeleton::Node* near = nullptr;
        for (const auto& m : u.nodes)
          if (!near || (Eigen::Vector2d(m.x, m.y) - p).norm() < (Eigen::Vector2d(near->x, near->y) - p).norm())
            near = &m;
        ASSERT_NE(near, nullptr);
        worst = std::max(worst, (Eigen::Vector2d(near->x, near->y) - p).norm() / std::max(w, h));
        labels = labels && near->label == n.label;
      }
      same += labels;
      EXPECT_TRUE(labels) << animal << " transform " << k;
    }
  }
  std::cout << "mirrored and turned casts: " << same << "/24 with the same graph and labels, nodes within "
            << 100 * worst << " % of the size\n";
  // Measured: 24 of 24, within 0.05 % (a node of the goat's moved by a third of a pixel).
  EXPECT_EQ(same, 24);
  EXPECT_LT(worst, 0.002);
}

TEST(SkeletonFromMask, AMeshGivesTheSkeletonOfItsImage) {
  const DrawnCharacter c = draw_character(animal_anatomy("camel"), 900);
  test::TempDir tmp;
  MeshOptions mo;
  mo.triangles = 2000;
  write_mesh(mesh_from_image(Image{c.image, true}, "camel", mo).mesh, tmp.file("camel.obj"));
  const FileSkeleton from_mesh = skeleton_from_file(tmp.file("camel.obj"));
  const Skeleton from_image = skeleton_from_mask(coverage(c.image));
  const EndScore a = score_ends(from_mesh.skeleton, visible_ends(c), 0.05 * c.image.rows);
  const EndScore b = score_ends(from_image, visible_ends(c), 0.05 * c.image.rows);
  EXPECT_GE(a.found, b.found - 1) << counts(from_mesh.skeleton) << " vs " << counts(from_image);
}

TEST(SkeletonFromMask, TooSmallOrTooThinShapesAreInputErrors) {
  cv::Mat tiny(50, 50, CV_8U, cv::Scalar(0));
  cv::rectangle(tiny, {20, 20, 4, 4}, 255, cv::FILLED);
  EXPECT_THROW(skeleton_from_mask(tiny), InputError);
  cv::Mat empty(50, 50, CV_8U, cv::Scalar(0));
  EXPECT_THROW(skeleton_from_mask(empty), InputError);
}

TEST(SkeletonFromMask, RealDrawingsEndTheirLegsHeadAndTailInEndNodes) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  nlohmann::json landmarks;
  std::ifstream(data + "/landmarks/landmarks.json") >> landmarks;
  EndScore all;
  int heads = 0, images = 0;
  std::string short_of;
  std::vector<cv::Mat> overlays;
  std::vector<std::string> captions;
  for (const auto& [key, v] : landmarks.items()) {
    const FileSkeleton f = skeleton_from_file(test::public_drawing(data, key));
    cv::Mat picture = f.picture;
    if (picture.channels() != 4) cv::cvtColor(picture, picture, cv::COLOR_BGR2BGRA);
    overlays.push_back(skeleton_overlay(picture, f.skeleton, 500)), captions.push_back(key);
    std::vector<Eigen::Vector2d> ends;
    auto add = [&](const nlohmann::json& p) {
      if (p.is_array() && p.size() == 2 && p[0].is_number()) ends.emplace_back(p[0].get<double>(), p[1].get<double>());
    };
    add(v["head_tip"]), add(v["tail_tip"]);
    for (const auto& p : v["front_hooves"]) add(p);
    for (const auto& p : v["hind_hooves"]) add(p);
    const double tol = 0.08 * cv::boundingRect(f.mask).height;
    const EndScore one = score_ends(f.skeleton, ends, tol);
    if (one.found < one.ends) short_of += " " + key + " " + std::to_string(one.found) + "/" + std::to_string(one.ends);
    all.add(one);
    if (!v["head_tip"].is_null()) { // the muzzle, not an ear, ends the head
      heads += score_ends(f.skeleton, {ends.front()}, tol).found;
      ++images;
    }
  }
  // A contact sheet of every overlay, for a person to look at, when asked for (it shows data that may not
  // be committed, so it goes only where RETARGET2D_ARTIFACTS points).
  if (const char* dir = std::getenv("RETARGET2D_ARTIFACTS"))
    cv::imwrite(std::string(dir) + "/skeletons-real.png", contact_sheet(overlays, captions, 6, 320));
  std::cout << "real drawings: ends found " << all.found << "/" << all.ends << ", heads " << heads << "/" << images
            << " (short:" << short_of << ")\n";
  // Measured 131/137 ends within 8 % of the height, 24 of 24 heads (short: camel-2 and camel-4, whose front
  // hooves lie on the image border, camel-1's flat forefoot, dog-3's and dog-4's paws).
  EXPECT_GE(all.recall(), 0.94);
  EXPECT_EQ(heads, images);
}
