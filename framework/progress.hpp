#pragma once
// Progress of a long run on stderr: a bar with phase, step, rate and time left on a terminal; plain lines
// every few seconds otherwise (logs, CI).
#include <chrono>
#include <cstdint>
#include <string>

namespace rockdem {

class Progress {
 public:
  explicit Progress(bool enabled);
  void begin_phase(const std::string& name);
  // fraction in [0, 1] when the stop condition allows an estimate, negative otherwise. `at_most`: the phase
  // may end sooner, on a condition no estimate can see coming (a drop after the peak), so the time left is an
  // upper bound; `note` says how far that condition is.
  void update(uint64_t phase_step, double fraction, bool at_most = false, const std::string& note = "");
  void end_phase(uint64_t phase_step, const std::string& reason);
  bool enabled() const { return enabled_; }

 private:
  bool enabled_, tty_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace rockdem
