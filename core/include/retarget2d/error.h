#pragma once
#include <stdexcept>
#include <string>

namespace retarget2d {

// Bad input from the user (a file, a value, an option). The command line turns it into exit code 2 with its
// message as the one line on stderr, so the message names the input and what is wrong with it.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Prefixes an input error with the name of the file it came from, so messages from deep inside read
// "horse.png: no foreground".
[[noreturn]] inline void rethrow_with_file(const std::string& file, const InputError& e) {
  throw InputError(file + ": " + e.what());
}

} // namespace retarget2d
