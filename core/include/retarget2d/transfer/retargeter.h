#pragma once
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/matching/match_skeletons.h"
#include "retarget2d/mesh/face_locator.h"
#include "retarget2d/mesh/untangle.h"
#include "retarget2d/motion/motion_joints.h"
#include "retarget2d/motion/part_motions.h"
#include "retarget2d/transfer/bone_changes.h"
#include "retarget2d/transfer/deformation_solver.h"
#include "retarget2d/transfer/leg_slits.h"
#include "retarget2d/transfer/triangle_bones.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace retarget2d {

// How the legs move (method 4): the paper's rotation copy, or foot placement.
enum class Transfer { Rotations, Feet };
// Transfer from its spelling on the command line and in Python: "rotations" or "feet". Throws InputError
// naming `option` (e.g. "--transfer") otherwise.
Transfer transfer_from_string(const std::string& text, const std::string& option = "transfer");
// InputError unless `matcher` is "default" or "paper".
void check_matcher(const std::string& matcher);

struct RetargetOptions {
  MatchOptions match;              // eta, gamma and pairs given by hand
  std::string matcher = "default"; // or "paper" (InputError otherwise)
  Beta beta;                       // scale across each bone (method 3.1); default one
  // The root's motion is the reference trunk's, its translation scaled by this; 0 takes the size ratio of
  // the two characters (the square root of their area ratio).
  double root_scale = 0;
  // The reference's torso, whose rigid fit moves the root: its vertices within this fraction of the
  // trunk's half-thickness of the trunk line (measured: 0.3 to 0.5 best; 1.0 no better than one part).
  double torso = 0.4;
  // Weight of the soft constraints that pin the root (relative to the mesh's area): only translation is
  // left free by the gradients, so a small weight pins it without fighting them (firm constraints at
  // every node fold triangles at the joints).
  double weight = 1e-3;
  // Foot placement's constraint weight at the feet (same units): firm enough that the feet land, soft
  // enough that the legs' gradients still shape them.
  double foot_weight = 0.05;
  // Carry the reference's near-rigid parts onto the target through the matched skeleton, so a target
  // triangle follows the bone of the reference part it corresponds to rather than its nearest bone. Off by
  // default: measured on the project's pairs (transfer_table) it loses 0.1 to 0.4 % of vertex error and
  // 0.01 to 0.03 IoU against the nearest bone inside the shape, which already gives the leg tops inside the
  // body to their legs.
  bool carry_parts = false;
  // How much of each target triangle's matrix is the reference's own deformation gradient at the
  // corresponding place (through the triangle's matched chord: as far along it and as far across it, in
  // half-thicknesses), turned into the target's orientation; the rest is its bones' rotation copy. Where
  // the reference's parts meet, and where its near leg stretches over its body, its triangles shear and
  // stretch in ways no bone's rotation says. Measured (transfer_table): 0.7 lowers the vertex error on 35
  // of 36 rows, the other level (the gallops by 0.11 to 0.25 % of the height, self-transfer by 0.06 to
  // 0.24 %) and turns fewer triangles over on the MPEG-7 silhouettes; 0.85 and up turned 2 over on Sumner's
  // camel; 0 turns it off.
  double carry_gradients = 0.7;
  // Give the target a connection node for each of the reference's motion joints it has no node for
  // (with_reference_joints), at the same share of the way along the matched limb, from a first match.
  bool reference_joints = true;
  // Rotations: every bone turns as its matched reference bone. Feet: the legs instead reach, by inverse
  // kinematics on their own bones, where the matched reference feet are relative to the hip or withers
  // (in the torso's frame, the path scaled by the ratio of leg lengths); the rest as Rotations.
  Transfer transfer = Transfer::Rotations;
  // Foot placement bends each leg bone at most this far (degrees) from the rotation copy: it corrects the
  // copy, it does not replace it (unbounded, knees and paws folded).
  double ik_limit = 15;
  // How far each triangle's bone matrix is blended with its neighbours', in median bone half-thicknesses.
  double smoothing = 0.5;
  // Frames with a triangle turned over are solved again, up to this many times, with the matrices around
  // such triangles relaxed to their neighbourhood's mean (0: never).
  int repairs = 8;
  // Then, where triangles are still turned over (crushed past flat at a notch a joint bends into), their
  // vertices are moved locally until none is (untangle), in at most this many sweeps (0: never).
  int untangle = 16;
  // Weight of soft constraints holding a vertex at each junction and connection node (but the root, the
  // slit stems' and the ends) where the skeleton chained from the root puts it, in units of the mesh's mean
  // triangle area (so a finer mesh, whose single vertex carries less of the shape, is not held harder). The
  // gradients alone leave each limb's position to their integral from the root, and blended joints lose
  // some of each turn on the way: in self-transfer the feet landed 2 to 3 % of the height off while the
  // chained nodes were within 0.4 to 1.5 %. Measured (transfer_table): vertex error 0.3 to 1.6 % lower on
  // every pair; 0.2 and up turned triangles over where the near and far front legs part (up to 0.02: none
  // on any pair at 2k triangles; at 10k, a weight not scaled by the triangles' area turned 8 over on the
  // panther walk onto the cat, this none); 0 turns it off.
  double node_weight = 0.02;
};

// One retargeted frame.
struct RetargetFrame {
  Eigen::MatrixX2d V;     // #V by 2 target vertex positions
  Eigen::MatrixX2d nodes; // #nodes by 2 transfer skeleton nodes, chained from the root
  int flipped = 0;        // triangles whose orientation turned over (after the repairs and the untangling)
  int untangled = 0;      // triangles the untangling turned back
  double energy = 0;      // the solve's residual, sum area ||D - G||^2 (pixels^2; G as the last repair relaxed it)
  double solve_ms = 0;    // the solves with their flip checks (each repair's too) and the untangling
};

// The whole transfer (method 3 and 4), built once from a reference sequence and a target and shared by the
// command line, the viewer and the console. The reference's joints, the match, every chord's change in
// every frame, the triangles' blended bones and the factorised solver are kept; frame(t) costs the bones'
// matrices down the tree (and foot placement's inverse kinematics), one sparse product, a right-hand side
// and two triangular solves (again for each repair).
//
// How a target triangle moves: each target bone follows a chord of the reference skeleton, the two
// reference nodes matched to the nearest matched nodes at its ends (so a knee the other side lacks does not
// cut a limb's chord); it takes the chord's turn and length ratio in its own frame, mirrored when the
// characters face opposite ways. A target triangle follows the bone nearest to it inside the shape
// (majority-smoothed over its neighbours), or with carry_parts the bone the reference's near-rigid parts
// give it: its position relative to its nearest bone, carried onto the reference through the matched
// skeleton, lands in a reference part, and that part's bone is the chord whose turns agree with the part's
// own rigid motion. The root (the middle of the target's trunk) moves as a rigid fit of the reference's
// torso places it (its vertices along the trunk line) and turns as the reference trunk's chord does; the
// skeleton is chained from it bone by bone, and a vertex at
// each junction and connection node is held, softly, where the chain puts the node. At a target junction matched by
// several reference nodes (a shoulder the motion finds per leg beside the junction both legs leave), a chord starts at
// the one on its own path, so it never runs up one leg and down the other.
class Retargeter {
public:
  // The reference's joints are found from `reference` (motion_joints) unless given. `stems`: legs the
  // target's mesh is slit between (target_from_image); the transfer gives each its own stem.
  Retargeter(Sequence reference, Mesh target, Skeleton target_skeleton, const RetargetOptions& options = {},
             const MotionJoints* joints = nullptr, std::vector<LegStem> stems = {});

  int frames() const { return static_cast<int>(reference_.frames.size()); }
  // The target in reference frame t (0-based).
  RetargetFrame frame(int t) const;

  // New matching weights and matcher ("default" or "paper"): re-matches and re-assigns triangles; the factor
  // is kept (it depends on the mesh and the constrained vertices only: the root's, the nodes' and, with foot
  // placement, the feet's, which stay unless the match moves them). The weights pick the paper matcher's
  // pairs; the default matcher's come from the body plan, and the weights only score them. A match with fewer
  // than three node pairs that move the target throws InputError, everything left as it was.
  void set_matching(double eta, double gamma, const std::string& matcher);
  void set_weights(double eta, double gamma) { set_matching(eta, gamma, options_.matcher); }
  void set_matcher(const std::string& matcher) { set_matching(options_.match.eta, options_.match.gamma, matcher); }
  // A new cross-bone scale: only the per-frame right-hand side changes.
  void set_beta(const Beta& beta) { options_.beta = beta; }
  // Rotation copy or foot placement: foot placement adds constraints at the feet, so switching refactorises
  // once (a new constraint set); frames stay a right-hand side each.
  void set_transfer(Transfer transfer);

  const Sequence& reference() const { return reference_; }
  const MotionJoints& joints() const { return joints_; }
  const Mesh& target() const { return target_; }
  const Skeleton& target_skeleton() const { return target_skeleton_; } // as matched
  // The skeleton the transfer moves: the matched one with slit stems doubled (split_stems). RetargetFrame's
  // nodes and face_bones() index it.
  const Skeleton& transfer_skeleton() const { return transfer_skeleton_; }
  const SkeletonMatch& match() const { return match_; }
  const RetargetOptions& options() const { return options_; }
  // #F bone index per target face (into transfer_skeleton().bones).
  const Eigen::VectorXi& face_bones() const { return face_bone_; }
  // The target's faces back to front: the far legs, the body, the near legs.
  const std::vector<int>& face_order() const { return draw_order_; }
  double root_scale() const { return root_scale_; }

private:
  // The reference's corrected skeleton onto the target's, by o's matcher and weights.
  SkeletonMatch match_target(const RetargetOptions& o) const;
  std::set<int> parted() const; // target node ids where slit legs part
  // InputError when fewer than three of the match's pairs move the target (not shared, not where legs part).
  void check_pairs(const SkeletonMatch& match) const;
  void rematch(SkeletonMatch match); // applies it: chords, orientation, assignment, root
  void factorise(); // the solver for the current root vertices
  void smooth_face_bones();
  void blend_weights();
  void draw_order();

  Sequence reference_;
  MotionJoints joints_;
  std::vector<std::vector<Rigid2>> part_motion_; // per frame, per reference part
  Eigen::MatrixX4d ref_inverses_;                // #RF by 4 the reference's base edge-matrix inverses
  Mesh target_;
  Eigen::MatrixX2d V0_;
  Eigen::MatrixX3i F_;
  Skeleton target_skeleton_, transfer_skeleton_;
  std::vector<LegStem> stems_;
  RetargetOptions options_;

  SkeletonMatch match_;
  Eigen::Matrix2d Q_ = Eigen::Matrix2d::Identity(); // reference to target orientation (rotation or mirror)
  double root_scale_ = 1;
  // Per target bone, oriented away from the root: parent and child node indices, the chord it follows
  // (index into chords_, -1: it keeps its parent bone's turn), and its parent bone (-1 at the root).
  Eigen::MatrixX2i oriented_;
  std::vector<int> bone_chord_, bone_parent_, bone_order_;
  Eigen::MatrixX2i chords_; // #chords by 2 reference node indices
  struct Leg {
    std::vector<int> bones; // from the trunk down to the foot
    int top = 0, foot = 0;  // target node indices
    bool front = false;     // a front leg (else hind)
    int ref_top = 0, ref_foot = 0;
    double scale = 1;         // target leg length over the reference's
    Eigen::VectorXi vertices; // the foot's, held by foot placement's constraints
  };
  std::vector<Leg> legs_;
  Eigen::VectorXi face_bone_;
  Eigen::VectorXi face_reference_; // #F the reference face each target face corresponds to (-1: none), per match
  std::vector<int> draw_order_;
  int root_node_ = 0;
  Eigen::Vector2d root_target_ = Eigen::Vector2d::Zero(), root_reference_ = Eigen::Vector2d::Zero();
  // constrained_: the root's vertices, the nodes' (node_weight), then with foot placement every leg's foot's.
  Eigen::VectorXi root_vertices_, constrained_;
  struct NodePin {
    int vertex = 0, node = 0, bone = 0; // held vertex, transfer node index, the node's bone its triangle follows
  };
  std::vector<NodePin> node_pins_;
  DeformationSolver solver_;
  Eigen::MatrixX4d inverses_;               // target base edge-matrix inverses, for the energy and flips
  Eigen::VectorXd area_;                    // #F target face areas
  UntangleData untangle_;                   // the target's, at rest
  int smoothing_passes_ = 0;                // rings of neighbours that `smoothing` reaches at this mesh's density
  std::vector<std::vector<int>> face_next_; // per target face, the faces sharing an edge with it
  Eigen::SparseMatrix<double, Eigen::RowMajor> blend_;   // #F by #bones: each face's bone weights
  Eigen::SparseMatrix<double, Eigen::RowMajor> average_; // #F by #F: a face's area-weighted neighbourhood mean
  TriangleBones near_;                                   // nearest transfer bone inside the shape, per face
  std::unique_ptr<FaceLocator> ref_faces_;               // the reference's base mesh, for point lookups
  // Base node positions: the reference's (corrected) and the transfer skeleton's, its pivots moved.
  Eigen::MatrixX2d RB_, TB_;
  Eigen::MatrixX2d RV_;                                // the reference's base mesh: #V by 2 positions,
  Eigen::MatrixX3i RF_;                                //   #F by 3 faces
  std::vector<std::vector<BoneChange>> chord_changes_; // per frame, per chord
  std::vector<Rigid2> torso_;                          // per frame, the reference torso's rigid motion
};

} // namespace retarget2d
