#pragma once
// The error every reader and command throws for bad input (a scenario file, a script, a trace, a
// command-line value): its message names the file, the key or line, the value and what is allowed. The
// commands print it and exit 2; the app shows it.
#include <stdexcept>

namespace snakesim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace snakesim
