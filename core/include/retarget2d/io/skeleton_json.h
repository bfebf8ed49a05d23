#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <opencv2/core.hpp>
#include <string>

namespace retarget2d {

// `retarget2d.skeleton/1` text (see the interface): nodes with id, x, y, label (and radius, the local
// half-thickness, when known); bones with id, from, to, path, length (along the path) and, when known,
// radius (one per path point).
std::string skeleton_to_json(const Skeleton& skeleton);

// Writes skeleton_to_json atomically.
void write_skeleton(const Skeleton& skeleton, const std::string& path);

// A skeleton from `retarget2d.skeleton/1` text, validated: the format tag, unique node and bone ids,
// finite coordinates, labels A, C or E, bones between existing nodes, a path of at least two points
// (a bone without one runs straight from node to node), and one connected graph. Throws InputError
// naming `name` and the first problem.
Skeleton skeleton_from_json(const std::string& text, const std::string& name);

// Reads and validates a skeleton file (see skeleton_from_json).
Skeleton read_skeleton(const std::string& path);

// Throws InputError naming `name` unless every node and path point lies inside `mask` (CV_8U, nonzero
// inside) or within `tolerance` pixels of it.
void check_inside(const Skeleton& skeleton, const cv::Mat& mask, double tolerance, const std::string& name);

} // namespace retarget2d
