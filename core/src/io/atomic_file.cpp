#include "retarget2d/io/atomic_file.h"

#include "retarget2d/error.h"

#include <filesystem>
#include <random>

namespace fs = std::filesystem;

namespace retarget2d {

void check_writable(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(path + ": the folder " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw InputError(path + ": is a directory");
}

void write_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  check_writable(path);
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  std::random_device rd;
  const fs::path tmp =
      dir / ("." + target.stem().string() + ".tmp" + std::to_string(rd() % 1000000) + target.extension().string());
  try {
    write(tmp.string());
    fs::rename(tmp, target);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

} // namespace retarget2d
