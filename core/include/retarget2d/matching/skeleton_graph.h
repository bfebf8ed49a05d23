#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <map>
#include <vector>

namespace retarget2d {

// A skeleton as the matchers walk it: nodes by index (the order of skeleton.nodes), each with its links.
struct SkeletonGraph {
  struct Link {
    int to = 0, bone = 0; // neighbour's node index, bone index
    double length = 0;    // along the bone
  };
  std::map<int, int> index;            // node id -> node index
  std::vector<std::vector<Link>> next; // per node index
  std::vector<double> bone_r;          // per bone: mean half-thickness along it
  double longest = 0;                  // the longest bone
  explicit SkeletonGraph(const Skeleton& skeleton);

  // Shortest paths from node `from` (through the nodes flagged in `allowed` only, when given): distance to
  // each node and the node before it.
  void paths(int from, std::vector<double>& dist, std::vector<int>& prev,
             const std::vector<bool>* allowed = nullptr) const;
  // The shortest path from `from` to the nearest other node flagged in `goal`, `from` first; {from} when
  // none is reachable.
  std::vector<int> path_to(int from, const std::vector<bool>& goal) const;
};

// The share of the angles (degrees) in `a` that have a partner in `b` within `tolerance`, lines paired
// greedily by smallest difference (the paper's step 1, eqs. 4 to 6); 1 when both are empty.
double angles_agreeing(std::vector<double> a, std::vector<double> b, double tolerance);

} // namespace retarget2d
