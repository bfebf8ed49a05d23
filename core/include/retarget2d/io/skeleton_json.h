#pragma once
#include "retarget2d/skeleton/skeleton.h"

#include <string>

namespace retarget2d {

// `retarget2d.skeleton/1` text (see the interface): nodes with id, x, y, label; bones with id, from, to, path.
std::string skeleton_to_json(const Skeleton& skeleton);

// Writes skeleton_to_json atomically.
void write_skeleton(const Skeleton& skeleton, const std::string& path);

} // namespace retarget2d
