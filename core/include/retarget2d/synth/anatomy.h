#pragma once
#include <Eigen/Core>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace retarget2d {

// A side-view cartoon quadruped as a tree of tapered capsules hanging from the hip: the project's own
// characters, with exact ground truth, for the demo, for tests and for teaching.
//
// Lengths are in body lengths (hip to withers = 1), angles in degrees in image axes (0 = the facing
// direction, 90 = down), both absolute: a posed anatomy is just another anatomy (see posed()).
struct Anatomy {
  enum class Layer { Far, Body, Near }; // drawing order: far legs, then body, then near legs
  enum class Tone { Coat, Shade, Dark, Mane, Light };
  struct Segment {
    std::string name;   // the point this segment ends at ("knee_front_near")
    std::string parent; // the joint it hangs from; "hip" is the root
    double length = 0, angle = 0;
    double r0 = 0, r1 = 0; // radius at the start and at the end
    Layer layer = Layer::Body;
    Tone tone = Tone::Coat;
    // false: a shape carried rigidly by its parent (hump, mane, tuft), drawn but not a skeleton bone.
    bool bone = true;
    double along = 1;  // where it starts on the parent's segment: 0 at its start, 1 at the parent joint
    double offset = 0; // and how far off that segment's axis, to its left (up, when it points forward)
    // A carried shape whose far end sticks out as a tip of its own (a camel's hump, as the shared camels'
    // landmarks list "hump_top"): its end is among the drawn character's extras.
    bool landmark = false;
  };
  std::string animal;
  std::vector<Segment> segments; // parents before children; within a layer, in drawing order
  Eigen::Vector2d hip = Eigen::Vector2d::Zero();
  bool paws = false;  // paws (rounded, pointing forward) instead of hooves (dark, pointing down)
  bool paces = false; // walks with both legs of one side together (camels)
  cv::Scalar coat, shade, dark, mane, light; // BGR colours of the tones
};

// The dark outline drawn around every capsule, in body lengths.
constexpr double kOutlineWidth = 0.018;

// Both ends of every segment, in the anatomy's order.
struct SegmentEnds {
  std::vector<Eigen::Vector2d> start, end;
};
SegmentEnds segment_ends(const Anatomy& anatomy);

// Every joint (the hip and each bone segment's end), by name.
std::map<std::string, Eigen::Vector2d> joint_positions(const Anatomy& anatomy);

// The index of the segment named `name`; throws std::logic_error when there is none.
int segment_index(const Anatomy& anatomy, const std::string& name);

// True for the end of a leg ("foot_front_near").
bool is_foot(const std::string& name);

// How a pose changes the rest anatomy: the hip moves, everything turns about it by `pitch`, each segment
// (and all that hangs from it) turns by its `bend`, and its length scales by its `stretch`.
struct Pose {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double pitch = 0;
  std::map<std::string, double> bend;    // degrees, by segment name
  std::map<std::string, double> stretch; // factors, by segment name
};

// The anatomy in `pose`, then moved up or down so that its lowest foot stands where the rest anatomy's
// lowest foot stands.
Anatomy posed(const Anatomy& rest, const Pose& pose);

// Height of the lowest foot's sole: the ground line the anatomy stands on.
double ground_line(const Anatomy& anatomy);

// Lengthens each leg's last downward segment so that every foot stands on the lowest foot's ground line.
void stand_on_ground(Anatomy& anatomy);

} // namespace retarget2d
