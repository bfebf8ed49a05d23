#include "retarget2d/error.h"
#include "retarget2d/io/skeleton_json.h"
#include "retarget2d/mesh/mesh_from_image.h"
#include "retarget2d/mesh/mesh_quality.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/synth/sheets.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <sstream>

using namespace retarget2d;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

} // namespace

TEST(Character, CommittedDataIsWhatTheGeneratorDraws) {
  for (const std::string& animal : animal_names()) {
    const std::string dir = std::string(RETARGET2D_SOURCE_DIR) + "/data/characters/" + animal;
    const DrawnCharacter c = draw_character(animal_anatomy(animal, 0));
    const cv::Mat committed = cv::imread(dir + "/image.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(committed.size(), c.image.size()) << animal;
    EXPECT_EQ(cv::norm(committed, c.image, cv::NORM_INF), 0) << animal;
    EXPECT_EQ(slurp(dir + "/skeleton.json"), skeleton_to_json(c.skeleton) + "\n") << animal;
    EXPECT_EQ(slurp(dir + "/landmarks.json"), landmarks_to_json(c) + "\n") << animal;
  }
  const cv::Mat sheet = cv::imread(std::string(RETARGET2D_SOURCE_DIR) + "/data/pictures/cast.png");
  const cv::Mat drawn = cast_sheet();
  ASSERT_EQ(sheet.size(), drawn.size());
  EXPECT_EQ(cv::norm(sheet, drawn, cv::NORM_INF), 0);
}

TEST(Character, EachAnimalHasTheFeaturesThatTellItApart) {
  const std::map<std::string, std::vector<std::string>> tips{{"goat", {"horn_tip", "beard_tip"}},
                                                             {"deer", {"antler_tip", "tine_front", "tine_top"}},
                                                             {"cat", {"ear_tip", "ear_tip_far"}},
                                                             {"wolf", {"ear_tip", "ear_tip_far"}}};
  for (const auto& [animal, names] : tips) {
    const DrawnCharacter c = draw_character(animal_anatomy(animal));
    for (const auto& n : names) EXPECT_EQ(c.extras.count(n), 1u) << animal << " has no " << n;
  }
  // Shapes that are not bones: the camel's hump, the lion's mane and tuft, the wolf's brush.
  for (const auto& [animal, shape] : std::vector<std::pair<std::string, std::string>>{
           {"camel", "hump"}, {"lion", "mane"}, {"lion", "tuft"}, {"wolf", "brush"}, {"horse", "mane"}}) {
    const Anatomy a = animal_anatomy(animal);
    EXPECT_FALSE(a.segments[segment_index(a, shape)].bone) << animal << " " << shape;
  }
  EXPECT_TRUE(animal_anatomy("cat").paws);
  EXPECT_FALSE(animal_anatomy("horse").paws);
  EXPECT_TRUE(animal_anatomy("camel").paces);
}

TEST(Character, SeedsReachFromStandingToAFullGallop) {
  // Feet spread: from all four under the body to legs stretched fore and aft.
  double lo = INFINITY, hi = 0;
  for (unsigned seed = 1; seed < 40; ++seed) {
    const DrawnCharacter c = draw_character(animal_anatomy("horse", seed), 400);
    const double reach =
        std::abs(c.front_hooves[0].x() - c.hind_hooves[0].x()) / (c.joints.at("withers") - c.joints.at("hip")).norm();
    lo = std::min(lo, reach), hi = std::max(hi, reach);
  }
  EXPECT_GT(hi / lo, 2.0) << lo << " .. " << hi;
}

TEST(Character, EverySeedMeshesIntoOneComponentWithJointsInside) {
  for (const std::string& animal : animal_names())
    for (unsigned seed = 0; seed < 12; ++seed) {
      const Anatomy anatomy = animal_anatomy(animal, seed);
      const DrawnCharacter c = draw_character(anatomy, 600);
      Image im{c.image, true};
      const ForegroundMask fg = foreground_mask(im);
      const ImageMesh m = mesh_from_foreground(fg, c.image.cols, c.image.rows, {});
      EXPECT_EQ(mesh_quality(m.mesh, 20.7).components, 1) << animal << " seed " << seed;
      for (const auto& [name, p] : c.joints)
        EXPECT_GT(fg.mask.at<uchar>(static_cast<int>(p.y()), static_cast<int>(p.x())), 0)
            << animal << " seed " << seed << ": " << name << " outside the silhouette";
      // Every tip sits on the drawn outline: opaque two pixels in from it, towards its joint (a carried
      // shape's, a hump's, towards the joint it is carried by).
      std::vector<std::pair<Eigen::Vector2d, std::string>> tips{{c.head_tip, "nose"},
                                                                {c.tail_tip, "tail_tip"},
                                                                {c.front_hooves[0], "foot_front_near"},
                                                                {c.front_hooves[1], "foot_front_far"},
                                                                {c.hind_hooves[0], "foot_hind_near"},
                                                                {c.hind_hooves[1], "foot_hind_far"}};
      for (const auto& [name, p] : c.extras) tips.emplace_back(p, name);
      for (const auto& [tip, name] : tips) {
        const std::string joint = c.joints.count(name) ? name : anatomy.segments[segment_index(anatomy, name)].parent;
        const Eigen::Vector2d inside = tip + 2.0 * (c.joints.at(joint) - tip).normalized();
        EXPECT_GT(fg.mask.at<uchar>(static_cast<int>(inside.y()), static_cast<int>(inside.x())), 0)
            << animal << " seed " << seed << ": tip of " << joint;
      }
    }
}

TEST(Character, SeedsVaryTheProportions) {
  const DrawnCharacter a = draw_character(animal_anatomy("horse", 1)), b = draw_character(animal_anatomy("horse", 2));
  EXPECT_NE(a.image.size(), b.image.size());
  const auto labels = [](const Skeleton& s) {
    std::string out;
    for (const auto& n : s.nodes) out += n.label;
    return out;
  };
  EXPECT_EQ(labels(a.skeleton), labels(b.skeleton)); // same anatomy, same graph
}

TEST(Character, UnknownAnimalIsAnInputError) {
  EXPECT_THROW(animal_anatomy("unicorn"), InputError);
}
