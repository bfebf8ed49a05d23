#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace retarget2d {

// A character's skeleton graph in image pixel coordinates: nodes labelled by the paper's circle test
// (E: one line leaves the node, C: two, A: more) and bones as polylines along the shape between two nodes.
struct Skeleton {
  struct Node {
    int id = 0;
    double x = 0, y = 0;
    char label = 'E'; // 'A', 'C' or 'E'
  };
  struct Bone {
    int id = 0;
    int from = 0, to = 0;  // node ids
    Eigen::MatrixX2d path; // #P by 2 points from node `from` to node `to`, both ends included
  };
  std::vector<Node> nodes;
  std::vector<Bone> bones;
};

// Sets every node's label from its number of bones: 1 E, 2 C, more A (a lone node is E).
void label_by_degree(Skeleton& skeleton);

} // namespace retarget2d
