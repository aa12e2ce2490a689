#pragma once
#include <map>
#include <string>
#include <vector>

#include "framework/measure.hpp"

namespace rockdem {

struct RunContext {
  std::string run_dir;                    // empty: nothing is written (bench, check)
  std::vector<std::string> user_columns;  // recorded by phase scripts
  std::map<std::string, uint64_t> resume_bytes;  // resuming: bytes of each recorder's file at the checkpoint
};

// A recorder writes something every `interval()` steps; files go to the run folder under a temporary name
// and are renamed by finish() once whole.
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual uint64_t interval() const = 0;
  virtual void begin(const RunContext& ctx) = 0;
  virtual void record(const Simulation& sim, const std::string& phase, const Measures& m) = 0;
  virtual void finish(const Simulation& sim) = 0;
  // For checkpoints: the file it streams to and how much of it is written (0, "": nothing streamed).
  virtual std::string stream_name() const { return ""; }
  virtual uint64_t stream_bytes() { return 0; }
  // The phase it reports on, when it reports on one ("": all), so that a phase that does not exist is refused.
  virtual std::string phase_named() const { return ""; }
  // Whether its records in `phase` read the interior stress (a pass over the contacts at each of its record steps).
  virtual bool needs_interior_stress(const std::string& /*phase*/) const { return false; }
};

}  // namespace rockdem
