#include "retarget2d/io/text_file.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"

#include <fstream>

namespace retarget2d {

void write_text(const std::string& text, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream f(tmp, std::ios::binary);
    f << text << "\n";
    if (!f.flush()) throw InputError(path + ": cannot be written");
  });
}

} // namespace retarget2d
