#pragma once
#include <string>

namespace retarget2d {

// Writes `text` to `path` atomically (see write_atomically), with a final newline.
void write_text(const std::string& text, const std::string& path);

} // namespace retarget2d
