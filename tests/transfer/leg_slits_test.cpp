#include "retarget2d/image/foreground_mask.h"
#include "retarget2d/motion/motion_joints.h"
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/skeleton/skeleton_from_mask.h"
#include "retarget2d/synth/animals.h"
#include "retarget2d/synth/character.h"
#include "retarget2d/transfer/leg_slits.h"
#include "retarget2d/transfer/target_from_image.h"
#include "support/test_support.h"
#include "support/transfer_eval.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <iostream>

using namespace retarget2d;

namespace {

LegSlits slits_of(const Image& image) {
  const ForegroundMask m = foreground_mask(image);
  const Skeleton s = skeleton_from_mask(m.coverage);
  return leg_slits(m.mask, s, body_plan(s), image.bgra);
}

} // namespace

// The project's characters are drawn as cut-out puppets: each near leg's outline runs over the body, and
// the generator's own motions cut the leg free along it (leg_cuts). The flank cuts found from the drawing
// alone lie along those cuts, and each opens onto the background.
TEST(LegSlits, FlankCutsRunAlongTheNearLegsOutlineWhereTheGeneratorCutsIt) {
  int characters_cut = 0, total = 0;
  for (const std::string& animal : animal_names()) {
    const Anatomy a = animal_anatomy(animal);
    const DrawnCharacter c = draw_character(a, 1000);
    const LegSlits slits = slits_of(Image{c.image, true});
    ASSERT_EQ(slits.flanks.size(), c.image.size());
    const int pixels = cv::countNonZero(slits.flanks);
    EXPECT_EQ(cv::countNonZero(slits.flanks & ~slits.mask), 0) << animal << ": the flank cuts are cuts";
    if (pixels == 0) continue;
    ++characters_cut;
    // Near the generator's cuts: within 8 pixels (the cut runs beside the stroke the generator cuts along).
    cv::Mat near;
    cv::dilate(leg_cuts(a, c), near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {17, 17}));
    const int along = cv::countNonZero(slits.flanks & near);
    EXPECT_GE(along, 0.8 * pixels) << animal;
    // Each cut opens onto the background: every piece of it touches the outside.
    std::vector<cv::Mat> channels;
    cv::split(c.image, channels);
    cv::Mat outside = channels[3] < 128, pieces;
    cv::dilate(outside, outside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    const int n = cv::connectedComponents(slits.flanks, pieces, 8);
    for (int k = 1; k < n; ++k) EXPECT_GT(cv::countNonZero((pieces == k) & outside), 0) << animal << " cut " << k;
    total += n - 1;
    std::cout << animal << ": " << n - 1 << " flank cuts, " << pixels << " pixels, " << along
              << " within 8 of the generator's cuts\n";
  }
  // Measured: all eight cut, 2 to 4 cuts each (21 in all), 83 to 95 % of their pixels within 8 of the
  // generator's cuts.
  EXPECT_EQ(characters_cut, 8);
  EXPECT_GE(total, 16);
}

// Without outline strokes there is nothing to follow: a flat silhouette (the same drawing's mask, white
// on black) and a drawing with no outline get no flank cuts; the slits between legs stay.
TEST(LegSlits, NoFlankCutsWithoutOutlineStrokes) {
  const DrawnCharacter c = draw_character(animal_anatomy("panther"), 1000);
  cv::Mat alpha, silhouette(c.image.size(), CV_8UC4, cv::Scalar(0, 0, 0, 255));
  cv::extractChannel(c.image, alpha, 3);
  silhouette.setTo(cv::Scalar(255, 255, 255, 255), alpha > 127);
  const LegSlits flat = slits_of(Image{silhouette, false});
  EXPECT_EQ(cv::countNonZero(flat.flanks), 0);
  EXPECT_GT(cv::countNonZero(flat.mask), 0) << "the slits between the legs";
  const auto data = test::shared_data();
  if (!data) GTEST_SKIP() << "no ../shared/data for the real drawings";
  for (const char* path : {"/characters/glid/deer/image.png", "/characters/glid/horse/image.png",
                           "/motion/sumner_gallop_2d/camel/image.png"})
    EXPECT_EQ(cv::countNonZero(slits_of(read_image(*data + path)).flanks), 0) << path;
}

// The characters drawn with random proportions and poses (seeds 1 to 4 of the six targets), galloped by
// their pair's reference with and without flank cuts: the cuts turn no more triangles over and keep every
// foot in phase that was. Measured: 23 of the 24 cut; 10 triangle-frames turned over without the cuts, 6
// with (all on one camel), 21 of 24 in phase either way.
TEST(LegSlits, FlankCutsTurnNoMoreTrianglesOverOnRandomisedCharacters) {
  const Sequence horse = test::sequence_of(make_motion("horse", "gallop"));
  const Sequence panther = test::sequence_of(make_motion("panther", "gallop"));
  const MotionJoints horse_joints = motion_joints(horse), panther_joints = motion_joints(panther);
  int flipped[2] = {0, 0}, in_phase[2] = {0, 0}, cut = 0;
  for (const auto& [reference, target] : paper_pairs())
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const DrawnCharacter c = draw_character(animal_anatomy(target, seed), 1000);
      const bool horses = reference == "horse";
      for (const bool flanks : {false, true}) {
        TargetOptions o;
        o.flanks = flanks;
        const TargetCharacter t = target_from_image({c.image, true}, target, o);
        cut += flanks && cv::countNonZero(t.flanks) > 0;
        const Retargeter rt(horses ? horse : panther, t.mesh.mesh, t.skeleton, {},
                            horses ? &horse_joints : &panther_joints, t.stems);
        const test::TransferScore s = test::score_transfer(rt, nullptr);
        flipped[flanks] += s.flipped, in_phase[flanks] += s.feet_phase > 0.9;
      }
    }
  std::cout << cut << " of 24 cut; turned over " << flipped[0] << " without, " << flipped[1] << " with; in phase "
            << in_phase[0] << " and " << in_phase[1] << "\n";
  EXPECT_GE(cut, 20);
  EXPECT_LE(flipped[1], flipped[0]);
  EXPECT_GE(in_phase[1], in_phase[0]);
}
