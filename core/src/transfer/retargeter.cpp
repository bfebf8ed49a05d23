#include "retarget2d/transfer/retargeter.h"

#include "retarget2d/error.h"
#include "retarget2d/matching/body_plan.h"
#include "retarget2d/matching/paper_matcher.h"
#include "retarget2d/matching/skeleton_graph.h"
#include "retarget2d/mesh/cotan_laplacian.h"
#include "retarget2d/mesh/face_locator.h"
#include "retarget2d/motion/deformation_gradients.h"
#include "retarget2d/motion/motion_distance.h"
#include "retarget2d/transfer/reference_joints.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace retarget2d {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

Eigen::Matrix2d rotation(double theta) {
  Eigen::Matrix2d R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R;
}

// The ids of the transfer skeleton's nodes on slit stems (split_stems): each stem's nodes below its top in
// the matched skeleton, and their copies (ids past the matched skeleton's).
std::set<int> stem_nodes(const Skeleton& matched, const Skeleton& transfer, const std::vector<LegStem>& stems) {
  std::set<int> out;
  int first_copy = 0;
  for (const auto& n : matched.nodes) first_copy = std::max(first_copy, n.id + 1);
  for (const auto& n : transfer.nodes)
    if (n.id >= first_copy) out.insert(n.id);
  const SkeletonGraph g(matched);
  for (const LegStem& stem : stems) {
    if (!g.index.count(stem.top) || !g.index.count(stem.part)) continue;
    std::vector<bool> goal(matched.nodes.size(), false);
    goal[static_cast<size_t>(g.index.at(stem.top))] = true;
    for (const int i : g.path_to(g.index.at(stem.part), goal))
      if (matched.nodes[static_cast<size_t>(i)].id != stem.top) out.insert(matched.nodes[static_cast<size_t>(i)].id);
  }
  return out;
}

Eigen::MatrixX2d node_positions(const Skeleton& s) {
  Eigen::MatrixX2d P(static_cast<Eigen::Index>(s.nodes.size()), 2);
  for (size_t i = 0; i < s.nodes.size(); ++i) P.row(static_cast<Eigen::Index>(i)) << s.nodes[i].x, s.nodes[i].y;
  return P;
}

// A polyline with its half-thickness, walked by arc length.
struct Polyline {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> r, s; // radius and arc length at each point
  double length() const { return s.empty() ? 0 : s.back(); }
  void add(const Eigen::Vector2d& q, double radius) {
    if (!p.empty() && (q - p.back()).norm() == 0) return;
    s.push_back(p.empty() ? 0 : s.back() + (q - p.back()).norm());
    p.push_back(q), r.push_back(radius);
  }
  // Position, unit tangent and radius at arc length t (clamped).
  void at(double t, Eigen::Vector2d& q, Eigen::Vector2d& tangent, double& radius) const {
    if (p.size() < 2) {
      q = p.empty() ? Eigen::Vector2d::Zero() : p[0], tangent = Eigen::Vector2d::UnitX();
      radius = r.empty() ? 0 : r[0];
      return;
    }
    t = std::clamp(t, 0.0, s.back());
    const size_t i =
        std::min<size_t>(static_cast<size_t>(std::upper_bound(s.begin(), s.end(), t) - s.begin()), p.size() - 1);
    const size_t j = i - 1;
    const double w = s[i] > s[j] ? (t - s[j]) / (s[i] - s[j]) : 0;
    q = (1 - w) * p[j] + w * p[i];
    tangent = (p[i] - p[j]).normalized();
    radius = (1 - w) * r[j] + w * r[i];
  }
};

// The reference skeleton's path between two node indices, as one polyline from `a` to `b`.
Polyline chord_path(const Skeleton& s, const SkeletonGraph& g, int a, int b) {
  std::vector<double> dist;
  std::vector<int> prev;
  g.paths(a, dist, prev);
  std::vector<int> nodes{b};
  while (nodes.back() != a && prev[static_cast<size_t>(nodes.back())] >= 0)
    nodes.push_back(prev[static_cast<size_t>(nodes.back())]);
  std::reverse(nodes.begin(), nodes.end());
  Polyline out;
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const int u = nodes[k], v = nodes[k + 1];
    for (const auto& link : g.next[static_cast<size_t>(u)]) {
      if (link.to != v) continue;
      const Skeleton::Bone& bone = s.bones[static_cast<size_t>(link.bone)];
      const bool forward = g.index.at(bone.from) == u;
      const Eigen::Index n = bone.path.rows();
      for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Index j = forward ? i : n - 1 - i;
        const double r = bone.radius.size() == n ? bone.radius(j) : g.bone_r[static_cast<size_t>(link.bone)];
        out.add(bone.path.row(j).transpose(), r);
      }
      break;
    }
  }
  if (out.p.empty()) out.add(Eigen::Vector2d(s.nodes[static_cast<size_t>(a)].x, s.nodes[static_cast<size_t>(a)].y), 0);
  return out;
}

} // namespace

void check_matcher(const std::string& matcher) {
  if (matcher != "default" && matcher != "paper") throw InputError("matcher " + matcher + ": must be default or paper");
}

Transfer transfer_from_string(const std::string& text, const std::string& option) {
  if (text == "rotations") return Transfer::Rotations;
  if (text == "feet") return Transfer::Feet;
  throw InputError(option + " " + text + ": must be rotations or feet");
}

Retargeter::Retargeter(Sequence reference, Mesh target, Skeleton target_skeleton, const RetargetOptions& options,
                       const MotionJoints* joints, std::vector<LegStem> stems)
    : reference_(std::move(reference)), target_(std::move(target)), target_skeleton_(std::move(target_skeleton)),
      stems_(std::move(stems)), options_(options) {
  check_matcher(options_.matcher);
  joints_ = joints ? *joints : motion_joints(reference_);
  if (joints_.corrected.skeleton.nodes.empty()) throw InputError("the reference has no skeleton");
  if (target_skeleton_.nodes.empty() || target_skeleton_.bones.empty())
    throw InputError("the target's skeleton has no bone");
  mesh_to_matrices(reference_.base, RV_, RF_);
  const Eigen::MatrixX2d& RV = RV_;
  const Eigen::MatrixX3i& RF = RF_;
  const auto members = part_vertices(RF, joints_.parts, RV.rows());
  for (const auto& frame : reference_.frames) part_motion_.push_back(part_motions(RV, members, frame));
  ref_inverses_ = edge_matrix_inverses(RV, RF);
  mesh_to_matrices(target_, V0_, F_);
  inverses_ = edge_matrix_inverses(V0_, F_);
  area_ = signed_areas(V0_, F_).cwiseAbs();
  untangle_precompute(F_, V0_, untangle_);
  const FaceEdges edges = face_edges(target_);
  {
    std::vector<double> r;
    for (const auto& b : target_skeleton_.bones)
      for (Eigen::Index i = 0; i < b.radius.size(); ++i) r.push_back(b.radius(i));
    double edge = 0;
    for (Eigen::Index f = 0; f < F_.rows(); ++f)
      for (int k = 0; k < 3; ++k) edge += (V0_.row(F_(f, k)) - V0_.row(F_(f, (k + 1) % 3))).norm() / (3.0 * F_.rows());
    if (!r.empty() && edge > 0) {
      std::nth_element(r.begin(), r.begin() + static_cast<long>(r.size() / 2), r.end());
      // Face centroids one ring apart lie about two thirds of an edge apart.
      smoothing_passes_ = static_cast<int>(std::lround(options_.smoothing * r[r.size() / 2] / (0.66 * edge)));
    }
  }
  face_next_.assign(static_cast<size_t>(F_.rows()), {});
  for (Eigen::Index e = 0; e < edges.faces.rows(); ++e) {
    face_next_[static_cast<size_t>(edges.faces(e, 0))].push_back(edges.faces(e, 1));
    face_next_[static_cast<size_t>(edges.faces(e, 1))].push_back(edges.faces(e, 0));
  }
  const double ra = signed_areas(RV, RF).cwiseAbs().sum(), ta = area_.sum();
  // Characters of wildly different sizes are a units mistake (one in pixels, one in metres), not a pair.
  if (!(ra > 0) || !(ta > 0) || std::sqrt(std::max(ra, ta) / std::min(ra, ta)) > 20)
    throw InputError("the reference and the target differ in size by more than 20 times (" +
                     std::to_string(std::lround(std::sqrt(ra))) + " against " +
                     std::to_string(std::lround(std::sqrt(ta))) + " pixels, square roots of their areas)");
  root_scale_ = options_.root_scale > 0 ? options_.root_scale : std::sqrt(ta / ra);
  // The reference's joints the target lacks, from a first match; the match the transfer uses follows.
  if (options_.reference_joints)
    target_skeleton_ = with_reference_joints(target_skeleton_, joints_.corrected.skeleton, joints_.corrected.joint,
                                             match_target(options_), stems_);
  // What does not depend on the match: the skeleton the transfer moves (slit stems doubled), its nearest
  // bones inside the shape, the reference's faces for point lookups, the blend's neighbour averaging.
  transfer_skeleton_ = split_stems(target_skeleton_, stems_);
  near_ = triangle_bones(V0_, F_, transfer_skeleton_);
  ref_faces_ = std::make_unique<FaceLocator>(RV, RF);
  RB_ = node_positions(joints_.corrected.skeleton);
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index f = 0; f < F_.rows(); ++f) {
    t.emplace_back(f, f, area_(f));
    for (const int g : face_next_[static_cast<size_t>(f)]) t.emplace_back(f, g, area_(g));
  }
  average_.resize(F_.rows(), F_.rows());
  average_.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd norm = average_ * Eigen::VectorXd::Ones(F_.rows());
  average_ = norm.cwiseInverse().asDiagonal() * average_;
  SkeletonMatch match = match_target(options_);
  check_pairs(match);
  rematch(std::move(match));
  factorise();
}

void Retargeter::set_matching(double eta, double gamma, const std::string& matcher) {
  check_matcher(matcher);
  RetargetOptions o = options_;
  o.match.eta = eta, o.match.gamma = gamma, o.matcher = matcher;
  SkeletonMatch match = match_target(o);
  check_pairs(match); // before anything changes
  options_ = o;
  rematch(std::move(match));
  factorise();
}

void Retargeter::set_transfer(Transfer transfer) {
  options_.transfer = transfer;
  factorise();
}

void Retargeter::factorise() {
  // Only a new constraint set needs a new factor.
  std::vector<int> c(root_vertices_.data(), root_vertices_.data() + root_vertices_.size());
  std::vector<double> w(c.size(), options_.weight);
  if (options_.node_weight > 0)
    for (const NodePin& pin : node_pins_)
      c.push_back(pin.vertex), w.push_back(options_.node_weight / static_cast<double>(F_.rows()));
  if (options_.transfer == Transfer::Feet)
    for (const Leg& leg : legs_)
      for (const int v : leg.vertices) c.push_back(v), w.push_back(options_.foot_weight);
  const Eigen::VectorXi constrained = Eigen::Map<const Eigen::VectorXi>(c.data(), static_cast<Eigen::Index>(c.size()));
  if (solver_.factor && constrained.size() == constrained_.size() && constrained == constrained_) return;
  constrained_ = constrained;
  deformation_precompute(V0_, F_, constrained_,
                         Eigen::Map<const Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size())), solver_);
}

SkeletonMatch Retargeter::match_target(const RetargetOptions& o) const {
  const Skeleton& R = joints_.corrected.skeleton;
  return o.matcher == "paper" ? match_skeletons_paper(R, target_skeleton_, o.match)
                              : match_skeletons(R, target_skeleton_, o.match);
}

// The transfer moves the matched skeleton with slit stems doubled; where legs part is no longer a node
// both follow, so its pair is dropped and each leg's chord runs from the trunk down its own leg.
std::set<int> Retargeter::parted() const {
  std::set<int> out;
  for (const LegStem& stem : stems_) out.insert(stem.part);
  return out;
}

void Retargeter::check_pairs(const SkeletonMatch& match) const {
  // Fewer than three pairs that move the target leave its orientation and most bones undetermined.
  const std::set<int> parted_nodes = parted();
  const auto moving = std::count_if(match.pairs.begin(), match.pairs.end(),
                                    [&](const NodePair& p) { return !p.shared && !parted_nodes.count(p.target); });
  if (moving < 3)
    throw InputError("the target's skeleton cannot be matched to the reference's (" + std::to_string(moving) +
                     " node pairs)");
}

void Retargeter::rematch(SkeletonMatch match) {
  TB_ = node_positions(transfer_skeleton_); // the pivots below move some of them, per match
  const Skeleton& R = joints_.corrected.skeleton;
  match_ = std::move(match);
  const Skeleton& T = transfer_skeleton_;
  const std::set<int> parted = this->parted();
  const SkeletonGraph gr(R), gt(T);
  const Eigen::Index nt = static_cast<Eigen::Index>(T.nodes.size());
  std::vector<int> ref_of(static_cast<size_t>(nt), -1); // target node index -> matched reference node index
  for (const auto& p : match_.pairs)
    if (!p.shared && !parted.count(p.target))
      ref_of[static_cast<size_t>(gt.index.at(p.target))] = gr.index.at(p.reference);
  std::vector<int> target_of(R.nodes.size(), -1); // reference node index -> target node index, shared too
  for (const auto& p : match_.pairs)
    if (!parted.count(p.target)) target_of[static_cast<size_t>(gr.index.at(p.reference))] = gt.index.at(p.target);
  const auto matched_to = [&](int r) { return target_of[static_cast<size_t>(r)]; };
  const Eigen::MatrixX2d &RB = RB_, &TB = TB_;

  // Orientation: the orthogonal part of the least-squares linear map between matched nodes.
  {
    Eigen::Vector2d cr = Eigen::Vector2d::Zero(), ct = cr;
    int n = 0;
    for (Eigen::Index i = 0; i < nt; ++i)
      if (ref_of[static_cast<size_t>(i)] >= 0)
        cr += RB.row(ref_of[static_cast<size_t>(i)]).transpose(), ct += TB.row(i).transpose(), ++n;
    Q_.setIdentity();
    if (n >= 3) {
      cr /= n, ct /= n;
      Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
      for (Eigen::Index i = 0; i < nt; ++i)
        if (ref_of[static_cast<size_t>(i)] >= 0)
          H += (TB.row(i).transpose() - ct) * (RB.row(ref_of[static_cast<size_t>(i)]).transpose() - cr).transpose();
      const Eigen::JacobiSVD<Eigen::Matrix2d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Q_ = svd.matrixU() * svd.matrixV().transpose();
    }
  }
  const double sigma = Q_.determinant() < 0 ? -1.0 : 1.0;

  // The root: the middle of the target's trunk, moving as the reference's torso.
  const BodyPlan tp = match_.target_plan.trunk.empty() ? body_plan(T) : match_.target_plan;
  const BodyPlan rp = match_.reference_plan.trunk.empty() ? body_plan(R) : match_.reference_plan;
  root_target_ = 0.5 * (tp.hind + tp.front);
  root_reference_ = 0.5 * (rp.hind + rp.front);
  root_node_ = 0;
  for (Eigen::Index i = 0; i < nt; ++i)
    if ((TB.row(i).transpose() - root_target_).norm() < (TB.row(root_node_).transpose() - root_target_).norm())
      root_node_ = static_cast<int>(i);
  const FaceLocator& ref_faces = *ref_faces_;
  // The torso's motion: the rigid fit of the reference's vertices along its trunk line (within `torso` of
  // the trunk's half-thickness), which moves as the body does; the near-rigid part at the trunk's middle
  // when too few vertices lie there. Measured against that part alone: gallop errors 0.1 to 0.5 % lower.
  {
    const Eigen::MatrixX2d& RV = RV_;
    std::vector<int> band;
    for (Eigen::Index v = 0; v < RV.rows(); ++v) {
      const Eigen::Vector2d q = RV.row(v).transpose();
      double best = std::numeric_limits<double>::infinity(), r = 0;
      for (size_t i = 0; i < rp.trunk.size(); ++i) {
        const auto& na = R.nodes[static_cast<size_t>(rp.trunk[i])];
        const auto& nb = R.nodes[static_cast<size_t>(rp.trunk[std::min(i + 1, rp.trunk.size() - 1)])];
        const Eigen::Vector2d a(na.x, na.y), b(nb.x, nb.y);
        const double t =
            (b - a).squaredNorm() > 0 ? std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0) : 0;
        const double d = (a + t * (b - a) - q).norm();
        if (d < best) best = d, r = (1 - t) * na.radius + t * nb.radius;
      }
      if (best <= options_.torso * r) band.push_back(static_cast<int>(v));
    }
    torso_.clear();
    const int part = joints_.parts(ref_faces.locate(root_reference_).face);
    for (size_t t = 0; t < reference_.frames.size(); ++t)
      torso_.push_back(band.size() >= 10 ? part_motions(RV, {band}, reference_.frames[t])[0]
                                         : part_motion_[t][static_cast<size_t>(part)]);
    // It turns as the trunk's chord does (its two ends' tracks), the turn the trunk's bones take, so the
    // pinned root and the bones chained from it agree; the band's fit, which the legs' tops inside it pull
    // by 0.3 to 0.8 degrees on average (2 at most) on the project's motions, still places it.
    if (rp.trunk.size() >= 2) {
      const int hind = rp.trunk.front(), front = rp.trunk.back();
      const Eigen::Vector2d u0 = (RB_.row(front) - RB_.row(hind)).transpose();
      for (size_t t = 0; t < reference_.frames.size(); ++t) {
        const Eigen::Vector2d u = (joints_.tracks[t].row(front) - joints_.tracks[t].row(hind)).transpose();
        const Eigen::Vector2d at = torso_[t](root_reference_);
        torso_[t].R = rotation(std::atan2(u0.x() * u.y() - u0.y() * u.x(), u0.dot(u)));
        torso_[t].t = at - torso_[t].R * root_reference_;
      }
    }
  }

  // Bones oriented away from the root, in breadth-first order.
  const size_t nb = T.bones.size();
  oriented_.setConstant(static_cast<Eigen::Index>(nb), 2, -1); // -1: a bone the root cannot reach
  bone_parent_.assign(nb, -1);
  bone_order_.clear();
  std::vector<int> in_bone(static_cast<size_t>(nt), -1); // the bone a node was reached by
  std::vector<bool> seen(static_cast<size_t>(nt), false), done(nb, false);
  std::queue<int> queue;
  queue.push(root_node_), seen[static_cast<size_t>(root_node_)] = true;
  while (!queue.empty()) {
    const int u = queue.front();
    queue.pop();
    for (const auto& link : gt.next[static_cast<size_t>(u)]) {
      if (done[static_cast<size_t>(link.bone)] || seen[static_cast<size_t>(link.to)]) continue;
      done[static_cast<size_t>(link.bone)] = true;
      oriented_.row(link.bone) << u, link.to;
      bone_parent_[static_cast<size_t>(link.bone)] = in_bone[static_cast<size_t>(u)];
      in_bone[static_cast<size_t>(link.to)] = link.bone;
      bone_order_.push_back(link.bone);
      seen[static_cast<size_t>(link.to)] = true;
      queue.push(link.to);
    }
  }
  std::vector<int> degree(static_cast<size_t>(nt), 0), only_child(static_cast<size_t>(nt), -1);
  for (const int b : bone_order_) {
    ++degree[static_cast<size_t>(oriented_(b, 0))], ++degree[static_cast<size_t>(oriented_(b, 1))];
    only_child[static_cast<size_t>(oriented_(b, 0))] = b;
  }
  const auto length_of = [&](int b) { return bone_length(T.bones[static_cast<size_t>(b)]); };

  // Chords: each bone reaches up and down its chain of unmatched connection nodes to matched nodes.
  std::map<std::pair<int, int>, int> chord_id;
  std::vector<std::pair<int, int>> chord_list;
  bone_chord_.assign(nb, -1);
  std::vector<double> chain_before(nb, 0), chain_length(nb, 0);
  for (const int b : bone_order_) {
    int a = oriented_(b, 0), d = oriented_(b, 1);
    double before = 0, after = 0;
    while (ref_of[static_cast<size_t>(a)] < 0 && degree[static_cast<size_t>(a)] == 2 &&
           in_bone[static_cast<size_t>(a)] >= 0) {
      before += length_of(in_bone[static_cast<size_t>(a)]);
      a = oriented_(in_bone[static_cast<size_t>(a)], 0);
    }
    while (ref_of[static_cast<size_t>(d)] < 0 && degree[static_cast<size_t>(d)] == 2) {
      after += length_of(only_child[static_cast<size_t>(d)]);
      d = oriented_(only_child[static_cast<size_t>(d)], 1);
    }
    int ra = ref_of[static_cast<size_t>(a)], rd = ref_of[static_cast<size_t>(d)];
    if (ra < 0 || rd < 0 || ra == rd) continue;
    if (degree[static_cast<size_t>(a)] >= 3 || degree[static_cast<size_t>(d)] >= 3) {
      // At a target junction several reference nodes may be matched to one (a shoulder the motion finds
      // per leg beside the junction both legs leave): the chord starts (or ends) at the one of them on the
      // reference path between its ends that is nearest the other end, so it never runs up one leg and
      // down another.
      std::vector<bool> goal(R.nodes.size(), false);
      goal[static_cast<size_t>(rd)] = true;
      const std::vector<int> path = gr.path_to(ra, goal); // ra ... rd
      if (degree[static_cast<size_t>(a)] >= 3)
        for (const int r : path)
          if (r != rd && matched_to(r) == a) ra = r;
      if (degree[static_cast<size_t>(d)] >= 3)
        for (auto it = path.rbegin(); it != path.rend(); ++it)
          if (*it != ra && matched_to(*it) == d) rd = *it;
    }
    const auto [it, fresh] = chord_id.emplace(std::make_pair(ra, rd), static_cast<int>(chord_list.size()));
    if (fresh) chord_list.emplace_back(ra, rd);
    bone_chord_[static_cast<size_t>(b)] = it->second;
    chain_before[static_cast<size_t>(b)] = before;
    chain_length[static_cast<size_t>(b)] = before + length_of(b) + after;
  }
  // Pivots: the motion moved some reference nodes from where the drawing's skeleton put them onto the
  // hinges it found (corrected_skeleton); a target node whose chords all start at one such node moves as
  // it did (turned into the target's orientation, scaled by the two nodes' thickness), so the target's
  // bones turn about where the reference's do. Self-transfer: the panther's gallop 1.74 -> 1.35 %.
  {
    std::map<int, Eigen::Vector2d> extracted; // node id -> position before the correction
    for (const auto& n : joints_.extracted.nodes) extracted[n.id] = Eigen::Vector2d(n.x, n.y);
    std::vector<std::set<int>> starts(static_cast<size_t>(nt)); // per target node, its chords' first nodes
    for (const int b : bone_order_)
      if (bone_chord_[static_cast<size_t>(b)] >= 0)
        starts[static_cast<size_t>(oriented_(b, 0))].insert(
            chord_list[static_cast<size_t>(bone_chord_[static_cast<size_t>(b)])].first);
    for (Eigen::Index i = 0; i < nt; ++i) {
      if (starts[static_cast<size_t>(i)].size() != 1) continue;
      const int r = *starts[static_cast<size_t>(i)].begin();
      const auto& rn = R.nodes[static_cast<size_t>(r)];
      if (joints_.corrected.joint[static_cast<size_t>(r)] < 0 || !extracted.count(rn.id)) continue;
      const double scale = T.nodes[static_cast<size_t>(i)].radius / std::max(rn.radius, 1e-9);
      TB_.row(i) += (scale * Q_ * (RB.row(r).transpose() - extracted.at(rn.id))).transpose();
    }
  }
  chords_.resize(static_cast<Eigen::Index>(chord_list.size()), 2);
  for (size_t c = 0; c < chord_list.size(); ++c)
    chords_.row(static_cast<Eigen::Index>(c)) << chord_list[c].first, chord_list[c].second;
  // Every chord's turn and length ratio in every frame, once per match.
  chord_changes_.clear();
  for (const auto& track : joints_.tracks) chord_changes_.push_back(bone_changes(RB, track, chords_));
  // The legs foot placement moves: each matched foot, its bones up to the trunk and the reference nodes
  // matched to its two ends.
  legs_.clear();
  {
    const BodyPlan& plan = tp;
    std::vector<bool> on_trunk(static_cast<size_t>(nt), false);
    for (const int n : plan.trunk) on_trunk[static_cast<size_t>(n)] = true;
    std::vector<int> feet = plan.front_feet;
    feet.insert(feet.end(), plan.hind_feet.begin(), plan.hind_feet.end());
    std::vector<double> dist;
    std::vector<int> prev;
    for (const int foot : feet) {
      Leg leg;
      leg.foot = foot;
      leg.front = std::find(plan.front_feet.begin(), plan.front_feet.end(), foot) != plan.front_feet.end();
      int n = foot;
      double length = 0;
      while (!on_trunk[static_cast<size_t>(n)] && in_bone[static_cast<size_t>(n)] >= 0) {
        leg.bones.insert(leg.bones.begin(), in_bone[static_cast<size_t>(n)]);
        length += length_of(in_bone[static_cast<size_t>(n)]);
        n = oriented_(in_bone[static_cast<size_t>(n)], 0);
      }
      leg.top = n;
      leg.ref_foot = ref_of[static_cast<size_t>(foot)], leg.ref_top = ref_of[static_cast<size_t>(n)];
      if (leg.bones.empty() || leg.ref_foot < 0 || leg.ref_top < 0 || leg.ref_foot == leg.ref_top) continue;
      gr.paths(leg.ref_top, dist, prev);
      const double ref_length = dist[static_cast<size_t>(leg.ref_foot)];
      if (!std::isfinite(ref_length) || ref_length <= 0) continue;
      leg.scale = length / ref_length;
      // The foot's vertices: within half its half-thickness of the foot node (at least three).
      const Eigen::RowVector2d at = TB.row(foot);
      const double r = std::max(T.nodes[static_cast<size_t>(foot)].radius, 1e-9);
      std::vector<std::pair<double, int>> near;
      for (Eigen::Index v = 0; v < V0_.rows(); ++v) near.emplace_back((V0_.row(v) - at).norm(), static_cast<int>(v));
      std::partial_sort(near.begin(), near.begin() + std::min<long>(3, static_cast<long>(near.size())), near.end());
      std::vector<int> held;
      for (size_t k = 0; k < near.size(); ++k)
        if (k < 3 || near[k].first <= 0.5 * r) held.push_back(near[k].second);
      leg.vertices = Eigen::Map<const Eigen::VectorXi>(held.data(), static_cast<Eigen::Index>(held.size()));
      legs_.push_back(leg);
    }
  }

  // The target triangles: the bone nearest inside the shape, a triangle reached from the skeleton nearest
  // to nothing (cut off) following the root's first bone.
  const TriangleBones& near = near_;
  face_bone_ = near.bone;
  for (Eigen::Index f = 0; f < F_.rows(); ++f)
    if (face_bone_(f) < 0 || oriented_(face_bone_(f), 0) < 0) face_bone_(f) = bone_order_.front();
  // Where on the reference a target triangle lies: on its bone's chord's path, as far along the chain as
  // the triangle is along its bone's chain, and as far across, in the paths' half-thicknesses. False when
  // its bone has no chord.
  std::vector<Polyline> paths;
  for (const auto& [a, d] : chord_list) paths.push_back(chord_path(R, gr, a, d));
  const auto carried = [&](Eigen::Index f, Eigen::Vector2d& out) {
    const int b = near.bone(f);
    if (b < 0) return false;
    const int c = bone_chord_[static_cast<size_t>(b)];
    if (c < 0) return false;
    // Arc length from the chain's start (the bone's path runs from its `from` node, which may be its child).
    const bool forward = gt.index.at(T.bones[static_cast<size_t>(b)].from) == oriented_(b, 0);
    const double along = forward ? near.along(f) : length_of(b) - near.along(f);
    const double s =
        (chain_before[static_cast<size_t>(b)] + along) / std::max(chain_length[static_cast<size_t>(b)], 1e-9);
    Eigen::Vector2d q, tangent;
    double r;
    paths[static_cast<size_t>(c)].at(s * paths[static_cast<size_t>(c)].length(), q, tangent, r);
    const double across = (forward ? 1.0 : -1.0) * near.across(f) * sigma;
    out = q + across * r * Eigen::Vector2d(tangent.y(), -tangent.x());
    return true;
  };
  face_reference_.setConstant(F_.rows(), -1);
  if (options_.carry_gradients > 0)
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      Eigen::Vector2d p;
      if (carried(f, p)) face_reference_(f) = ref_faces.locate(p).face;
    }
  if (options_.carry_parts) {
    // Each reference part's chord: among the chords whose path crosses it, the one whose turns agree best
    // with the part's own rigid motion over the frames the mesh follows.
    const int parts = joints_.parts.size() ? joints_.parts.maxCoeff() + 1 : 0;
    std::vector<std::set<int>> crossing(static_cast<size_t>(parts));
    for (size_t c = 0; c < paths.size(); ++c)
      for (double t = 0; t <= paths[c].length(); t += std::max(paths[c].length() / 64, 1e-9)) {
        Eigen::Vector2d q, tangent;
        double r;
        paths[c].at(t, q, tangent, r);
        const auto hit = ref_faces.locate(q);
        if (hit.face >= 0 && hit.distance == 0)
          crossing[static_cast<size_t>(joints_.parts(hit.face))].insert(static_cast<int>(c));
        if (paths[c].length() == 0) break;
      }
    const auto& changes = chord_changes_;
    std::vector<int> part_chord(static_cast<size_t>(parts), -1);
    for (int p = 0; p < parts; ++p) {
      double best = std::numeric_limits<double>::infinity();
      for (const int c : crossing[static_cast<size_t>(p)]) {
        double cost = 0;
        for (size_t t = 0; t < changes.size(); ++t) {
          if (t < joints_.distance.frame_used.size() && !joints_.distance.frame_used[t]) continue;
          const Eigen::Matrix2d& Rp = part_motion_[t][static_cast<size_t>(p)].R;
          const double e = wrap(changes[t][static_cast<size_t>(c)].theta - std::atan2(Rp(1, 0), Rp(0, 0)));
          cost += e * e;
        }
        if (cost < best) best = cost, part_chord[static_cast<size_t>(p)] = c;
      }
    }

    std::vector<std::vector<int>> chord_bones(chord_list.size());
    for (const int b : bone_order_)
      if (bone_chord_[static_cast<size_t>(b)] >= 0)
        chord_bones[static_cast<size_t>(bone_chord_[static_cast<size_t>(b)])].push_back(b);
    // Chains hang from chains: a carried triangle may move to its bone's parent or child chain (a thigh region
    // inside the body, a trunk region reaching down a leg's top), never to a sibling (where a reference's near
    // and far legs overlap, their parts interleave).
    std::vector<int> chord_parent(chord_list.size(), -1);
    for (size_t c = 0; c < chord_list.size(); ++c) {
      int p = bone_parent_[static_cast<size_t>(chord_bones[c].front())];
      while (p >= 0 && bone_chord_[static_cast<size_t>(p)] < 0) p = bone_parent_[static_cast<size_t>(p)];
      chord_parent[c] = p >= 0 ? bone_chord_[static_cast<size_t>(p)] : -1;
    }
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      Eigen::Vector2d carried_to;
      if (!carried(f, carried_to)) continue;
      const int c = bone_chord_[static_cast<size_t>(near.bone(f))];
      const int landed = part_chord[static_cast<size_t>(joints_.parts(ref_faces.locate(carried_to).face))];
      if (landed < 0 || landed == c ||
          (chord_parent[static_cast<size_t>(landed)] != c && chord_parent[static_cast<size_t>(c)] != landed))
        continue;
      // The bone of that chord's chain nearest the triangle.
      const Eigen::Vector2d centroid = (V0_.row(F_(f, 0)) + V0_.row(F_(f, 1)) + V0_.row(F_(f, 2))).transpose() / 3.0;
      double nearest = std::numeric_limits<double>::infinity();
      for (const int k : chord_bones[static_cast<size_t>(landed)]) {
        const auto& path = T.bones[static_cast<size_t>(k)].path;
        for (Eigen::Index i = 0; i < path.rows(); ++i) {
          const double d = (path.row(i).transpose() - centroid).norm();
          if (d < nearest) nearest = d, face_bone_(f) = k;
        }
      }
    }
  }
  smooth_face_bones();
  blend_weights();
  draw_order();

  // The root's vertices: within the trunk's half-thickness of the root (at least three).
  const double r0 = std::max(T.nodes[static_cast<size_t>(root_node_)].radius, 1e-9);
  std::vector<std::pair<double, int>> by_distance;
  for (Eigen::Index v = 0; v < V0_.rows(); ++v)
    by_distance.emplace_back((V0_.row(v).transpose() - root_target_).norm(), static_cast<int>(v));
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<int> pinned;
  for (const auto& [d, v] : by_distance)
    if (d <= r0 || pinned.size() < 3) pinned.push_back(v);
  std::sort(pinned.begin(), pinned.end());
  root_vertices_ = Eigen::Map<const Eigen::VectorXi>(pinned.data(), static_cast<Eigen::Index>(pinned.size()));

  // The nodes' vertices: at each junction and connection node but the root and the slit stems', the nearest
  // vertex of a triangle following one of the node's bones. A stem's nodes are left free: its two copies sit
  // either side of the slit, and holding both tore the triangles above its top (the real camel: 14 turned
  // over in 24 frames). Ends are left free too: their node lies on the outline, where a finer mesh's tip
  // triangles turned over when held (100k triangles: 2), for 0.04 % of vertex error at most.
  node_pins_.clear();
  const std::set<int> stem = stem_nodes(target_skeleton_, T, stems_);
  for (Eigen::Index n = 0; n < nt; ++n) {
    if (n == root_node_ || stem.count(T.nodes[static_cast<size_t>(n)].id) ||
        gt.next[static_cast<size_t>(n)].size() == 1)
      continue;
    NodePin pin{-1, static_cast<int>(n), -1};
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      const int b = face_bone_(f);
      if (oriented_(b, 0) != n && oriented_(b, 1) != n) continue;
      for (int k = 0; k < 3; ++k) {
        const double d = (V0_.row(F_(f, k)) - TB.row(n)).norm();
        if (d < best) best = d, pin = {F_(f, k), static_cast<int>(n), b};
      }
    }
    if (pin.vertex >= 0) node_pins_.push_back(pin);
  }
}

void Retargeter::smooth_face_bones() {
  // Majority over each face and its edge neighbours, area-weighted, until nothing changes: removes the
  // specks a carried assignment leaves where parts meet, so neighbouring triangles do not pull apart.
  const auto& next = face_next_;
  const Eigen::VectorXd& area = area_;
  for (int pass = 0; pass < 16; ++pass) {
    Eigen::VectorXi out = face_bone_;
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      std::map<int, double> votes;
      votes[face_bone_(f)] += area(f);
      for (const int g : next[static_cast<size_t>(f)]) votes[face_bone_(g)] += area(g);
      double best = votes[face_bone_(f)];
      for (const auto& [bone, w] : votes)
        if (w > best) best = w, out(f) = bone;
    }
    if (out == face_bone_) break;
    face_bone_ = out;
  }
}

void Retargeter::draw_order() {
  // Of the two front (or hind) legs, the one with more of the drawing is the near one (the far leg shows
  // only where the near leg and the body leave it uncovered): far legs first, the near ones last, so legs
  // that cross in a frame overlap as they would.
  std::vector<int> layer(static_cast<size_t>(F_.rows()), 1);
  for (const bool front : {true, false}) {
    std::vector<const Leg*> pair;
    for (const Leg& leg : legs_)
      if (leg.front == front) pair.push_back(&leg);
    if (pair.size() != 2) continue;
    std::vector<int> leg_of(transfer_skeleton_.bones.size(), -1), faces(2, 0);
    for (int k = 0; k < 2; ++k)
      for (const int b : pair[static_cast<size_t>(k)]->bones) leg_of[static_cast<size_t>(b)] = k;
    // The bones the legs share (their top, where they hang from the same node) belong to neither.
    for (const int b : pair[0]->bones)
      if (std::find(pair[1]->bones.begin(), pair[1]->bones.end(), b) != pair[1]->bones.end())
        leg_of[static_cast<size_t>(b)] = -1;
    for (Eigen::Index f = 0; f < F_.rows(); ++f)
      if (leg_of[static_cast<size_t>(face_bone_(f))] >= 0)
        ++faces[static_cast<size_t>(leg_of[static_cast<size_t>(face_bone_(f))])];
    const int near = faces[0] >= faces[1] ? 0 : 1;
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      const int k = leg_of[static_cast<size_t>(face_bone_(f))];
      if (k >= 0) layer[static_cast<size_t>(f)] = k == near ? 2 : 0;
    }
  }
  draw_order_.resize(static_cast<size_t>(F_.rows()));
  std::iota(draw_order_.begin(), draw_order_.end(), 0);
  std::stable_sort(draw_order_.begin(), draw_order_.end(),
                   [&](int a, int b) { return layer[static_cast<size_t>(a)] < layer[static_cast<size_t>(b)]; });
}

void Retargeter::blend_weights() {
  // One-hot bone weights averaged over each face and its neighbours (area-weighted), `smoothing_passes_`
  // times: a sparse #F by #bones matrix, so a frame's blend is one sparse product whatever the reach.
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index f = 0; f < F_.rows(); ++f) t.emplace_back(f, face_bone_(f), 1.0);
  blend_.resize(F_.rows(), static_cast<Eigen::Index>(transfer_skeleton_.bones.size()));
  blend_.setFromTriplets(t.begin(), t.end());
  for (int pass = 0; pass < smoothing_passes_; ++pass) blend_ = (average_ * blend_).pruned(1e-4);
  // Pruning drops a little weight: each face's weights sum to one again, so no triangle shrinks.
  const Eigen::VectorXd sum = blend_ * Eigen::VectorXd::Ones(blend_.cols());
  blend_ = sum.cwiseInverse().asDiagonal() * blend_;
}

RetargetFrame Retargeter::frame(int t) const {
  if (t < 0 || t >= frames()) throw std::out_of_range("Retargeter::frame: no frame " + std::to_string(t));
  const size_t ft = static_cast<size_t>(t);
  const Eigen::MatrixX2d &RB = RB_, &TB = TB_;
  const std::vector<BoneChange>& changes = chord_changes_[ft];
  const double sigma = Q_.determinant() < 0 ? -1.0 : 1.0;
  const Rigid2& torso = torso_[ft];
  const double root_theta = sigma * std::atan2(torso.R(1, 0), torso.R(0, 0));
  const Eigen::Vector2d root = root_target_ + root_scale_ * Q_ * (torso(root_reference_) - root_reference_);

  RetargetFrame out;
  // Bone matrices down the tree, and the skeleton chained from the root; `fixed` overrides a bone's turn
  // (the legs' inverse kinematics), which bones without a chord of their own then inherit.
  const size_t nb = transfer_skeleton_.bones.size();
  std::vector<Eigen::Matrix2d> M(nb, Eigen::Matrix2d::Identity());
  std::vector<double> theta(nb, root_theta), alpha(nb, 1.0);
  const auto chain = [&](const std::map<int, double>& fixed) {
    out.nodes = TB;
    out.nodes.row(root_node_) =
        (root + rotation(root_theta) * (TB.row(root_node_).transpose() - root_target_)).transpose();
    for (const int b : bone_order_) {
      const size_t k = static_cast<size_t>(b);
      const int c = bone_chord_[k], parent = bone_parent_[k];
      if (fixed.count(b)) {
        theta[k] = fixed.at(b);
      } else if (c >= 0) {
        theta[k] = sigma * changes[static_cast<size_t>(c)].theta;
        alpha[k] = changes[static_cast<size_t>(c)].alpha;
      } else if (parent >= 0) {
        theta[k] = theta[static_cast<size_t>(parent)];
      }
      const int u = oriented_(b, 0), v = oriented_(b, 1);
      const Eigen::Vector2d d = (TB.row(v) - TB.row(u)).transpose();
      M[k] = bone_matrix(theta[k], alpha[k], across_scale(options_.beta, alpha[k]), d);
      out.nodes.row(v) = out.nodes.row(u) + (M[k] * d).transpose();
    }
  };
  chain({});
  const std::vector<double> copied = theta; // the rotation copy's turns, before foot placement bends them
  if (options_.transfer == Transfer::Feet && !legs_.empty()) {
    // Foot placement: each foot goes where its reference foot is relative to the hip (or withers), in the
    // torso's frame, the path scaled by the ratio of the legs' lengths; the leg's bones reach it by cyclic
    // coordinate descent from the rotation copy's pose.
    const Eigen::MatrixX2d& track = joints_.tracks[ft];
    std::map<int, double> fixed;
    for (const Leg& leg : legs_) {
      const Eigen::Vector2d moved =
          torso.R.transpose() * (track.row(leg.ref_foot) - track.row(leg.ref_top)).transpose();
      const Eigen::Vector2d rest = (RB.row(leg.ref_foot) - RB.row(leg.ref_top)).transpose();
      // The hip (or withers) where the torso's rigid motion puts it: the body the foot is placed against.
      const Eigen::Vector2d hip = root + rotation(root_theta) * (TB.row(leg.top).transpose() - root_target_);
      const Eigen::Vector2d goal = hip + rotation(root_theta) * ((TB.row(leg.foot) - TB.row(leg.top)).transpose() +
                                                                 leg.scale * Q_ * (moved - rest));
      std::vector<Eigen::Vector2d> p{out.nodes.row(leg.top).transpose()};
      for (const int b : leg.bones) p.push_back(out.nodes.row(oriented_(b, 1)).transpose());
      for (int iteration = 0; iteration < 16; ++iteration)
        // Joints from the foot's parent node up: the last bone (a paw, a hoof) keeps the copied turn, since
        // turning it alone to reach folded paws; a one-bone leg turns at its top.
        for (size_t j = p.size() - (p.size() > 2 ? 2 : 1); j-- > 0;) {
          const Eigen::Vector2d a = p.back() - p[j], b = goal - p[j];
          if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
          const Eigen::Matrix2d turn = rotation(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
          for (size_t k = j + 1; k < p.size(); ++k) p[k] = p[j] + turn * (p[k] - p[j]);
        }
      for (size_t j = 0; j < leg.bones.size(); ++j) {
        const int b = leg.bones[j];
        const Eigen::Vector2d d0 = (TB.row(oriented_(b, 1)) - TB.row(oriented_(b, 0))).transpose(),
                              d1 = p[j + 1] - p[j];
        fixed[b] = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
        const double limit = options_.ik_limit * kPi / 180;
        fixed[b] =
            theta[static_cast<size_t>(b)] + std::clamp(wrap(fixed[b] - theta[static_cast<size_t>(b)]), -limit, limit);
      }
    }
    chain(fixed);
  }
  // Each triangle's matrix: its bones' matrices by the blend weights (blend_weights).
  Eigen::MatrixX4d bones(static_cast<Eigen::Index>(nb), 4);
  for (size_t k = 0; k < nb; ++k)
    bones.row(static_cast<Eigen::Index>(k)) << M[k](0, 0), M[k](0, 1), M[k](1, 0), M[k](1, 1);
  Eigen::MatrixX4d G = blend_ * bones;
  if (options_.carry_gradients > 0) {
    // The reference's gradient D at each triangle's place, in the target's orientation: Q D Q^T (Q maps the
    // reference's directions onto the target's), turned further as far as foot placement turned the
    // triangle's bone away from the copy. Not where the reference's triangle is crushed to a fifth of its
    // area or turned over (a frame the 2D mesh cannot follow there).
    const double w = options_.carry_gradients;
    const Eigen::MatrixX2d& X = reference_.frames[ft];
    std::vector<Eigen::Matrix2d> turn(nb); // per bone: foot placement's turn, then Q
    for (size_t k = 0; k < nb; ++k) turn[k] = rotation(theta[k] - copied[k]) * Q_;
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      const int r = face_reference_(f);
      if (r < 0) continue;
      // D = [x2 - x1, x3 - x1] O^-1 of the reference's face in this frame (deformation_gradients, one face).
      Eigen::Matrix2d E, O;
      E.col(0) = (X.row(RF_(r, 1)) - X.row(RF_(r, 0))).transpose();
      E.col(1) = (X.row(RF_(r, 2)) - X.row(RF_(r, 0))).transpose();
      O << ref_inverses_(r, 0), ref_inverses_(r, 1), ref_inverses_(r, 2), ref_inverses_(r, 3);
      const Eigen::Matrix2d Dr = E * O;
      if (Dr.determinant() <= 0.2) continue;
      const Eigen::Matrix2d Dt = turn[static_cast<size_t>(near_.bone(f))] * Dr * Q_.transpose();
      G.row(f) = (1 - w) * G.row(f) + w * Eigen::RowVector4d(Dt(0, 0), Dt(0, 1), Dt(1, 0), Dt(1, 1));
    }
  }
  Eigen::MatrixX2d P(constrained_.size(), 2);
  const Eigen::Matrix2d Rr = rotation(root_theta);
  for (Eigen::Index k = 0; k < root_vertices_.size(); ++k)
    P.row(k) = (root + Rr * (V0_.row(root_vertices_(k)).transpose() - root_target_)).transpose();
  // Each node's vertex where the chained skeleton puts its node, offset as its bone turns it.
  Eigen::Index row = root_vertices_.size();
  if (options_.node_weight > 0)
    for (const NodePin& pin : node_pins_)
      P.row(row++) =
          out.nodes.row(pin.node) +
          (M[static_cast<size_t>(pin.bone)] * (V0_.row(pin.vertex) - TB.row(pin.node)).transpose()).transpose();
  if (options_.transfer == Transfer::Feet) {
    // Each foot's vertices follow its placed node, turned as the leg's last bone.
    for (const Leg& leg : legs_)
      for (const int v : leg.vertices)
        P.row(row++) = out.nodes.row(leg.foot) + (rotation(theta[static_cast<size_t>(leg.bones.back())]) *
                                                  (V0_.row(v) - TB.row(leg.foot)).transpose())
                                                     .transpose();
  }

  const auto start = std::chrono::steady_clock::now();
  Eigen::MatrixX4d target = G;
  // A triangle that turns over (a thin tail tip bending within one triangle) gets, with the faces around
  // it, the mean matrix of its neighbourhood, and the frame is solved again: one more right-hand side and
  // back-substitution each time, at most `repairs` times and only while a round turns some back.
  size_t last = std::numeric_limits<size_t>::max(); // triangles turned over after the previous round
  for (int round = 0;; ++round) {
    out.V = deformation_solve(solver_, target, P);
    const Eigen::MatrixX4d D = deformation_gradients(inverses_, F_, out.V);
    std::vector<Eigen::Index> turned;
    for (Eigen::Index f = 0; f < F_.rows(); ++f)
      if (!(D(f, 0) * D(f, 3) - D(f, 1) * D(f, 2) > 0)) turned.push_back(f);
    out.flipped = static_cast<int>(turned.size());
    // What the repairs cannot turn back the untangling does, far cheaper than another solve.
    const bool stuck = round >= 2 && turned.size() >= last;
    last = turned.size();
    if (turned.empty() || round >= options_.repairs || stuck) {
      out.energy = (area_.asDiagonal() * (D - target).rowwise().squaredNorm().matrix()).sum();
      if (!turned.empty() && options_.untangle > 0) {
        const int left = untangle_solve(untangle_, out.V, options_.untangle);
        out.untangled = out.flipped - left, out.flipped = left;
      }
      break;
    }
    std::vector<bool> region(static_cast<size_t>(F_.rows()), false);
    std::vector<Eigen::Index> ring = turned;
    for (const Eigen::Index f : ring) region[static_cast<size_t>(f)] = true;
    for (int grow = 0; grow < 2; ++grow) {
      std::vector<Eigen::Index> next;
      for (const Eigen::Index f : ring)
        for (const int g : face_next_[static_cast<size_t>(f)])
          if (!region[static_cast<size_t>(g)]) region[static_cast<size_t>(g)] = true, next.push_back(g);
      ring.swap(next);
    }
    Eigen::MatrixX4d relaxed = target;
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
      if (!region[static_cast<size_t>(f)]) continue;
      double w = area_(f);
      relaxed.row(f) = area_(f) * target.row(f);
      for (const int g : face_next_[static_cast<size_t>(f)]) relaxed.row(f) += area_(g) * target.row(g), w += area_(g);
      relaxed.row(f) /= w;
    }
    target = relaxed;
  }
  out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace retarget2d
