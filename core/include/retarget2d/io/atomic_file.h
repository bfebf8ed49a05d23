#pragma once
#include <functional>
#include <string>

namespace retarget2d {

// Writes `path` whole or not at all: `write` gets a temporary name in the same folder with the same
// extension (so format detection by extension still works), and the file is renamed onto `path` only
// when `write` returns. On any exception the temporary file is removed and the exception passes on.
// Throws InputError when the folder cannot be written.
void write_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Throws InputError unless `path` could be written: its folder exists and it is not itself a folder.
// Commands writing several files check them all first, so one bad path leaves none of them behind.
void check_writable(const std::string& path);

} // namespace retarget2d
