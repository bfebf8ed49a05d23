#pragma once
#include <Eigen/Core>
#include <vector>

namespace retarget2d {

// A character's skeleton graph in image pixel coordinates: nodes labelled by the paper's circle test
// (E: one line leaves the node, C: two, A: more) and bones as polylines along the shape between two nodes.
struct Skeleton {
  struct Node {
    int id = 0;
    double x = 0, y = 0;
    char label = 'E';   // 'A', 'C' or 'E'
    double radius = 0;  // half the shape's thickness at the node (0: unknown, as in a hand-made skeleton)
  };
  struct Bone {
    int id = 0;
    int from = 0, to = 0;   // node ids
    Eigen::MatrixX2d path;  // #P by 2 points from node `from` to node `to`, both ends included
    Eigen::VectorXd radius; // #P half-thickness of the shape at each path point (empty: unknown)
  };
  std::vector<Node> nodes;
  std::vector<Bone> bones;
};

// Sets every node's label from its number of bones: 1 E, 2 C, more A (a lone node is E).
void label_by_degree(Skeleton& skeleton);

// Length of a bone along its path (the geodesic length matching step 2 compares).
double bone_length(const Skeleton::Bone& bone);

// The bones meeting at node `id`, as indices into skeleton.bones.
std::vector<int> bones_at(const Skeleton& skeleton, int id);

// The node with id `id`; throws std::out_of_range when there is none.
const Skeleton::Node& node(const Skeleton& skeleton, int id);

// Splits bone `bone` (an index into skeleton.bones) at its path point `at` (0 < at < #P - 1) with a new
// connection node at q, of radius `radius`, that point moved onto it: the first half keeps the bone's
// place and id, the second is appended with a new id. Returns the new node's id.
int split_bone(Skeleton& skeleton, size_t bone, Eigen::Index at, const Eigen::Vector2d& q, double radius);

} // namespace retarget2d
