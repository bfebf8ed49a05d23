#include "retarget2d/matching/body_plan.h"

#include "retarget2d/matching/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace retarget2d {
namespace {

// A leg heads away from the trunk within about 63 degrees of the ground direction (a galloping foreleg
// reaches forward).
constexpr double kLegCos = 0.45;
// ... and is at least three times as long as it is thick (a hump or a rump's corner is not).
constexpr double kLegAspect = 3;

using Link = SkeletonGraph::Link;

Eigen::Vector2d at(const Skeleton& s, int n) {
  return {s.nodes[static_cast<size_t>(n)].x, s.nodes[static_cast<size_t>(n)].y};
}

} // namespace

BodyPlan body_plan(const Skeleton& s) {
  BodyPlan plan;
  const int N = static_cast<int>(s.nodes.size());
  plan.role.assign(static_cast<size_t>(N), Role::Other);
  plan.frame = Eigen::MatrixX2d::Zero(N, 2);
  if (N == 0) return plan;
  const SkeletonGraph g(s);
  double R = 0;
  for (const double r : g.bone_r) R = std::max(R, r);
  for (const auto& b : s.bones)
    if (b.radius.size() > 0) R = std::max(R, b.radius.maxCoeff());

  // One end of the skeleton seen from a candidate trunk: where its path reaches the trunk (attach, and the
  // node after it on the way to the end), how long and how thick that path is, and where the end lies;
  // `pivot`, the first node on the way that could end a trunk (a junction, a sharp bend) or else the end
  // itself.
  struct Limb {
    int end = 0, attach = 0, first = 0, pivot = 0;
    double length = 0, r = 0;
  };
  std::vector<bool> pivots(static_cast<size_t>(N), false); // the candidate trunks' ends, below
  auto limbs_of = [&](const std::vector<int>& trunk) {
    std::vector<bool> on(static_cast<size_t>(N), false);
    for (const int t : trunk) on[static_cast<size_t>(t)] = true;
    std::vector<Limb> out;
    std::vector<double> dist;
    std::vector<int> prev;
    for (int e = 0; e < N; ++e) {
      if (on[static_cast<size_t>(e)] || g.next[static_cast<size_t>(e)].size() != 1) continue;
      g.paths(e, dist, prev);
      int attach = -1;
      for (const int t : trunk)
        if (std::isfinite(dist[static_cast<size_t>(t)]) &&
            (attach < 0 || dist[static_cast<size_t>(t)] < dist[static_cast<size_t>(attach)]))
          attach = t;
      if (attach < 0) continue;
      const int first = prev[static_cast<size_t>(attach)];
      Limb l{e, attach, first >= 0 ? first : e, attach, dist[static_cast<size_t>(attach)], 0};
      double weighted = 0;
      for (int n = attach; n != e && n >= 0;) {
        // walk back towards e along the shortest-path tree rooted at e
        const int p = prev[static_cast<size_t>(n)];
        for (const Link& k : g.next[static_cast<size_t>(n)])
          if (k.to == p) weighted += k.length * g.bone_r[static_cast<size_t>(k.bone)];
        if (l.pivot == attach && p >= 0 && (p == e || pivots[static_cast<size_t>(p)])) l.pivot = p;
        n = p;
      }
      l.r = l.length > 0 ? weighted / l.length : 0;
      out.push_back(l);
    }
    return out;
  };

  // Candidate trunks: the paths between two junctions or connection nodes where the skeleton bends by more
  // than 45 degrees (a hip whose two legs run glued down to the knee, where they part, is such a bend, not
  // a junction); without two junctions, between any two nodes.
  std::vector<int> junctions;
  for (int n = 0; n < N; ++n)
    if (g.next[static_cast<size_t>(n)].size() >= 3) junctions.push_back(n);
  if (junctions.size() >= 2)
    for (int n = 0; n < N; ++n) {
      const auto& two = g.next[static_cast<size_t>(n)];
      if (two.size() != 2) continue;
      const Eigen::Vector2d x = at(s, two[0].to) - at(s, n), y = at(s, two[1].to) - at(s, n);
      if (x.norm() > 0 && y.norm() > 0 && x.dot(y) / (x.norm() * y.norm()) > std::cos(M_PI - M_PI / 4))
        junctions.push_back(n);
    }
  if (junctions.size() < 2) {
    junctions.clear();
    for (int n = 0; n < N; ++n) junctions.push_back(n);
  }
  for (const int n : junctions) pivots[static_cast<size_t>(n)] = true;
  double size = 1;
  {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const auto& nd : s.nodes)
      x0 = std::min(x0, nd.x), x1 = std::max(x1, nd.x), y0 = std::min(y0, nd.y), y1 = std::max(y1, nd.y);
    size = std::max({1e-9, x1 - x0, y1 - y0});
  }

  // The structural model, scored for a trunk and a ground side: legs are ends whose path from the trunk is
  // at least 0.3 trunk lengths, leg-shaped, and heads away from it across, to the ground side; a quadruped
  // has legs at both ends of its trunk, its feet stand on one ground line (ends level with the lowest,
  // within 10 % of the size), and a trunk is thick (the mean of r - R/2 along it), long and straight: a
  // path that turns by more than 20 degrees at a junction (withers into a thick neck) pays a point per
  // radian of the sharpest turn past that, or a neck as thick as the body wins on length. The trunk runs
  // from hip to shoulder, no further and no shorter: it pays two points per trunk length that reaches past
  // the last legs (a neck or tail taken into it), and a point at each end whose feet leave it heading on
  // along the trunk (within 45 degrees: the trunk stopped at a hump's junction short of the hip, or at
  // the middle of a stubby body), towards both the next node and the next pivot: the next node alone may
  // be a knee close by on one drawing and a fetlock far down on another, and a hind leg stretched back
  // heads on towards its foot. Upright drawings (image y down) win near-ties.
  struct Candidate {
    double score = -INFINITY;
    std::vector<int> trunk;
    Eigen::Vector2d down = Eigen::Vector2d::UnitY();
  };
  auto evaluate = [&](const std::vector<int>& trunk, const Eigen::Vector2d& down) {
    const Eigen::Vector2d a = at(s, trunk.front()), b = at(s, trunk.back());
    const double L = std::max((b - a).norm(), 0.05 * size);
    const Eigen::Vector2d u =
        (b - a).norm() > 1e-9 ? Eigen::Vector2d((b - a) / (b - a).norm()) : Eigen::Vector2d::UnitX();
    double thick = 0, length = 0;
    for (size_t k = 1; k < trunk.size(); ++k)
      for (const Link& l : g.next[static_cast<size_t>(trunk[k])])
        if (l.to == trunk[k - 1]) {
          thick += l.length * (g.bone_r[static_cast<size_t>(l.bone)] - 0.5 * R), length += l.length;
        }
    thick = length > 0 && R > 0 ? thick / (R * length) : 0;
    // Feet stand on one ground line: how many ends lie level with the lowest, across the ground direction.
    double ground = -INFINITY;
    for (int e = 0; e < N; ++e)
      if (g.next[static_cast<size_t>(e)].size() == 1) ground = std::max(ground, at(s, e).dot(down));
    int level = 0;
    for (int e = 0; e < N; ++e)
      if (g.next[static_cast<size_t>(e)].size() == 1 && at(s, e).dot(down) >= ground - 0.1 * size) ++level;
    int at_a = 0, at_b = 0;
    double first_leg = 1, last_leg = 0;
    bool runs_on_a = false, runs_on_b = false;
    std::vector<std::pair<double, bool>> runs[2]; // per end: each leg's drop, and whether it runs on
    for (const Limb& l : limbs_of(trunk)) {
      const Eigen::Vector2d reach = at(s, l.end) - at(s, l.attach);
      if (l.length < 0.3 * L || l.length < kLegAspect * l.r || reach.norm() < 1e-9 ||
          down.dot(reach) / reach.norm() < kLegCos)
        continue;
      const double x = (at(s, l.attach) - a).dot(u) / L;
      (x < 0.5 ? at_a : at_b) += 1;
      first_leg = std::min(first_leg, x), last_leg = std::max(last_leg, x);
      auto heads_on = [&](int to) {
        const Eigen::Vector2d step = at(s, to) - at(s, l.attach);
        return step.norm() > 0 && (x < 0.5 ? -1.0 : 1.0) * step.dot(u) / step.norm() > std::cos(M_PI / 4);
      };
      const bool runs_on = heads_on(l.first) && heads_on(l.pivot);
      runs[x < 0.5 ? 0 : 1].emplace_back(down.dot(reach), runs_on);
    }
    // Only the feet, the two legs that drop furthest at an end, say where the trunk ends (a tail hanging
    // from the rump would say the trunk stops short of it).
    for (int end = 0; end < 2; ++end) {
      std::sort(runs[end].rbegin(), runs[end].rend());
      for (size_t k = 0; k < runs[end].size() && k < 2; ++k)
        if (runs[end][k].second) (end == 0 ? runs_on_a : runs_on_b) = true;
    }
    const double past_legs = last_leg >= first_leg ? std::max(0.0, first_leg) + std::max(0.0, 1 - last_leg) : 0;
    double turn = 0;
    for (size_t k = 1; k + 1 < trunk.size(); ++k) {
      const Eigen::Vector2d in = at(s, trunk[k]) - at(s, trunk[k - 1]), out = at(s, trunk[k + 1]) - at(s, trunk[k]);
      if (in.norm() > 0 && out.norm() > 0)
        turn = std::max(turn, std::acos(std::clamp(in.dot(out) / (in.norm() * out.norm()), -1.0, 1.0)));
    }
    return std::min(at_a, 2) + std::min(at_b, 2) + (at_a > 0 && at_b > 0 ? 2.0 : 0.0) + 4 * thick + std::min(level, 4) +
           0.5 * L / size + (down.y() > 0 ? 0.3 : 0.0) - std::max(0.0, turn - M_PI / 9) - 2 * past_legs -
           (runs_on_a ? 1.0 : 0.0) - (runs_on_b ? 1.0 : 0.0);
  };
  Candidate best, runner_up;
  std::vector<double> dist;
  std::vector<int> prev;
  for (const int a : junctions) {
    g.paths(a, dist, prev);
    for (const int b : junctions) {
      if (b <= a || !std::isfinite(dist[static_cast<size_t>(b)])) continue;
      std::vector<int> trunk;
      for (int n = b; n != -1; n = prev[static_cast<size_t>(n)]) trunk.push_back(n);
      std::reverse(trunk.begin(), trunk.end());
      const Eigen::Vector2d d = at(s, trunk.back()) - at(s, trunk.front());
      const Eigen::Vector2d across =
          d.norm() > 1e-9 ? Eigen::Vector2d(-d.y() / d.norm(), d.x() / d.norm()) : Eigen::Vector2d::UnitY();
      for (const Eigen::Vector2d& down : {across, Eigen::Vector2d(-across)}) {
        const double score = evaluate(trunk, down);
        if (score > best.score)
          runner_up = best, best = {score, trunk, down};
        else if (score > runner_up.score)
          runner_up = {score, trunk, down};
      }
    }
  }
  if (best.trunk.empty()) best.trunk = {0};
  plan.trunk = best.trunk;
  plan.down = best.down;
  const double side_margin = std::isfinite(runner_up.score) ? std::min(1.0, (best.score - runner_up.score) / 2) : 1.0;

  Eigen::Vector2d a = at(s, plan.trunk.front()), b = at(s, plan.trunk.back());
  const double L = std::max((b - a).norm(), 0.05 * size);
  Eigen::Vector2d u = (b - a).norm() > 1e-9 ? Eigen::Vector2d((b - a) / (b - a).norm()) : Eigen::Vector2d::UnitX();
  std::vector<Limb> limbs = limbs_of(plan.trunk);
  auto along = [&](int node) { return (at(s, node) - a).dot(u) / L; };
  auto leg_shaped = [&](const Limb& l) {
    const Eigen::Vector2d reach = at(s, l.end) - at(s, l.attach);
    return l.length >= 0.3 * L && l.length >= kLegAspect * l.r && reach.norm() > 1e-9 &&
           plan.down.dot(reach) / reach.norm() >= kLegCos;
  };
  // Feet stand on the ground: at each half of the trunk, the two leg-shaped ends that drop furthest, as long
  // as they drop at least half as far as the lowest (a tail hanging down, a grazing head, the strands of a
  // tail of hair are no feet).
  auto drop = [&](const Limb& l) { return (at(s, l.end) - at(s, l.attach)).dot(plan.down); };
  std::vector<bool> leg(limbs.size(), false), foot(limbs.size(), false);
  auto find_legs = [&] {
    for (const bool front : {false, true}) {
      std::vector<std::pair<double, size_t>> group;
      for (size_t i = 0; i < limbs.size(); ++i)
        if (leg_shaped(limbs[i]) && (along(limbs[i].attach) >= 0.5) == front) group.emplace_back(drop(limbs[i]), i);
      std::sort(group.rbegin(), group.rend());
      // Two ends of one foot (toe and heel) count once: the second within 0.15 trunk lengths of a deeper one.
      int feet = 0;
      for (size_t k = 0; k < group.size(); ++k) {
        const size_t i = group[k].second;
        bool same = false;
        for (size_t j = 0; j < k; ++j)
          same = same || (leg[group[j].second] &&
                          (at(s, limbs[i].end) - at(s, limbs[group[j].second].end)).norm() < 0.15 * L);
        leg[i] = group[k].first >= 0.5 * group[0].first && (same || feet < 2);
        foot[i] = leg[i] && !same;
        feet += foot[i];
      }
      // Of one foot's ends, the one furthest along the leg stands for it (a paw's toe, not its heel).
      for (const auto& [d, i] : group)
        for (const auto& [e, j] : group)
          if (foot[i] && leg[j] && !foot[j] && limbs[j].length > limbs[i].length &&
              (at(s, limbs[i].end) - at(s, limbs[j].end)).norm() < 0.15 * L)
            foot[i] = false, foot[j] = true;
    }
  };
  find_legs();

  // A head or tail reaches out beyond its end of the trunk (a hump or a mane rises from the middle, a rump's
  // corner is less than three times as long as it is thick).
  auto beyond = [&](size_t i, bool at_b) {
    const Limb& l = limbs[i];
    return !leg[i] && l.length >= 3 * l.r && (at_b ? along(l.end) > 0.75 : along(l.end) < 0.25);
  };
  // Thickness counts thrice: a long, thick tail (a panther's) may be as long and as heavy as a neck and head
  // by length * r^2, and the two then tie on noise (one connection node more or less on the tail).
  auto bulk = [&](size_t i) { return limbs[i].length * std::pow(limbs[i].r, 3); };

  // Head against tail: at each end of the trunk, the biggest limb beyond it by length * r^3 (neck and head
  // are thicker than a tail) times how far it stands out; the head side is the front.
  // Only limbs that stand out past the trunk's end by 0.15 trunk lengths, and by more than 1.5 times their
  // own thickness, count here: the corner of a round rump does not, a neck and head does.
  auto out = [&](size_t i, bool at_b) { return at_b ? along(limbs[i].end) - 1 : -along(limbs[i].end); };
  auto stands_out = [&](size_t i, bool at_b) {
    return beyond(i, at_b) && out(i, at_b) > 0.15 && out(i, at_b) * L > 1.5 * limbs[i].r;
  };
  auto headness = [&](bool at_b) {
    double top = 0;
    for (size_t i = 0; i < limbs.size(); ++i)
      if (stands_out(i, at_b)) top = std::max(top, bulk(i) * out(i, at_b));
    return top;
  };
  const double head_b = headness(true), head_a = headness(false);
  if (head_a > head_b) { // the head is at the trunk's first node: turn the trunk round
    std::reverse(plan.trunk.begin(), plan.trunk.end());
    std::swap(a, b);
    u = -u;
    find_legs();
  }
  const double head_margin = std::abs(head_a - head_b) / std::max(1e-12, head_a + head_b);
  plan.hind = a, plan.front = b;
  plan.confidence = 0.5 * (side_margin + head_margin);
  for (int k = 0; k < N; ++k) plan.frame.row(k) << along(k), (at(s, k) - a).dot(plan.down) / L;

  // Roles and tips. Each end's path from the trunk takes the end's role (a path shared by two ends, a leg
  // and a tail say, takes the first role given, legs first). The head is the biggest limb beyond the front;
  // the tail the one reaching furthest back.
  for (const int t : plan.trunk) plan.role[static_cast<size_t>(t)] = Role::Trunk;
  int head = -1, tail = -1;
  for (size_t i = 0; i < limbs.size(); ++i) {
    const Limb& l = limbs[i];
    if (leg[i]) {
      const double x = plan.trunk.size() > 1 ? along(l.attach) : along(l.end);
      if (foot[i]) (x >= 0.5 ? plan.front_feet : plan.hind_feet).push_back(l.end);
      continue;
    }
    if (stands_out(i, true) &&
        (head < 0 || bulk(i) * out(i, true) > bulk(static_cast<size_t>(head)) * out(static_cast<size_t>(head), true)))
      head = static_cast<int>(i);
    if (beyond(i, false) && (tail < 0 || along(l.end) < along(limbs[static_cast<size_t>(tail)].end)))
      tail = static_cast<int>(i);
  }
  auto mark = [&](int end, int attach, Role role) {
    std::vector<double> d;
    std::vector<int> p;
    g.paths(end, d, p);
    for (int n = attach; n >= 0 && n != end; n = p[static_cast<size_t>(n)])
      if (plan.role[static_cast<size_t>(n)] == Role::Other) plan.role[static_cast<size_t>(n)] = role;
    if (plan.role[static_cast<size_t>(end)] == Role::Other) plan.role[static_cast<size_t>(end)] = role;
  };
  for (const int f : plan.front_feet)
    for (const Limb& l : limbs)
      if (l.end == f) mark(f, l.attach, Role::FrontLeg);
  for (const int f : plan.hind_feet)
    for (const Limb& l : limbs)
      if (l.end == f) mark(f, l.attach, Role::HindLeg);
  // The other end of a foot (a heel beside the toe) belongs to its leg too.
  for (size_t i = 0; i < limbs.size(); ++i)
    if (leg[i] && !foot[i])
      mark(limbs[i].end, limbs[i].attach, along(limbs[i].attach) >= 0.5 ? Role::FrontLeg : Role::HindLeg);
  if (head >= 0) {
    // The head is the biggest limb at the front; its tip is the muzzle, the end of that head whose last
    // stretch (from the junction it leaves, through any connection nodes) is thickest (length * r^2): ears,
    // horns and antlers end in thin stretches. A muzzle does not point backwards (an ear standing up and
    // back from the crown was the longer, thicker stretch on the GLID deer): forward ends come first.
    const int attach = limbs[static_cast<size_t>(head)].attach;
    std::pair<bool, double> top{false, -1.0};
    for (size_t i = 0; i < limbs.size(); ++i) {
      const Limb& l = limbs[i];
      if (l.attach != attach || !stands_out(i, true)) continue;
      double length = 0, area = 0;
      int stop = l.end; // the junction (or attach) the last stretch leaves
      for (int n = l.end, from = -1; n >= 0;) {
        int next = -1;
        for (const Link& k : g.next[static_cast<size_t>(n)])
          if (k.to != from) {
            length += k.length, area += k.length * g.bone_r[static_cast<size_t>(k.bone)];
            next = k.to;
            break;
          }
        from = n, n = next;
        if (n >= 0) stop = n;
        if (n < 0 || g.next[static_cast<size_t>(n)].size() != 2 || n == attach) break;
      }
      const double r = length > 0 ? area / length : 0;
      const std::pair<bool, double> big{(at(s, l.end) - at(s, stop)).dot(u) >= 0, length * r * r};
      if (big > top) top = big, plan.head_tip = l.end;
    }
    mark(plan.head_tip, attach, Role::Head);
  }
  if (tail >= 0) {
    // Strands of one tail of hair (leaving the trunk by the same bone, as long within a tenth): the tip
    // ends the one reaching furthest from where they leave, not the one splayed furthest back.
    // (Bumps along a tail are shorter strands and stay out.)
    const Limb t = limbs[static_cast<size_t>(tail)];
    auto reach = [&](size_t i) { return (at(s, limbs[i].end) - at(s, t.attach)).norm(); };
    for (size_t i = 0; i < limbs.size(); ++i)
      if (!leg[i] && beyond(i, false) && limbs[i].attach == t.attach && limbs[i].first == t.first &&
          std::abs(limbs[i].length - t.length) < 0.1 * t.length && reach(i) > reach(static_cast<size_t>(tail)))
        tail = static_cast<int>(i);
    const int attach = limbs[static_cast<size_t>(tail)].attach;
    plan.tail_tip = limbs[static_cast<size_t>(tail)].end;
    mark(plan.tail_tip, attach, Role::Tail);
    // The other strands of a tail of hair: ends beyond the back whose path joins the tail's before the trunk.
    for (size_t i = 0; i < limbs.size(); ++i) {
      if (static_cast<int>(i) == tail || leg[i] || !beyond(i, false) || limbs[i].attach != attach) continue;
      const int joined = limbs[i].first;
      if (joined != limbs[i].end && plan.role[static_cast<size_t>(joined)] == Role::Tail)
        mark(limbs[i].end, attach, Role::Tail);
    }
  }
  auto by_along = [&](int x, int y) { return plan.frame(x, 0) < plan.frame(y, 0); };
  std::sort(plan.front_feet.begin(), plan.front_feet.end(), by_along);
  std::sort(plan.hind_feet.begin(), plan.hind_feet.end(), by_along);
  // How well the chosen plan fits a quadruped at all: two feet at each end, a head, a tail.
  const double fit = (std::min<size_t>(plan.front_feet.size(), 2) + std::min<size_t>(plan.hind_feet.size(), 2)) / 4.0 *
                     (plan.head_tip >= 0 ? 1.0 : 0.5) * (plan.tail_tip >= 0 ? 1.0 : 0.8);
  plan.confidence *= fit;
  return plan;
}

} // namespace retarget2d
