#pragma once
#include <stdexcept>
#include <string>

namespace rockdem {

// Bad input: the message is already the one line the user sees (file:line:col: key: what, expected).
// The command line maps it to exit status 2.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The simulation itself failed (instability, non-finite state). Exit status 1.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rockdem
