#pragma once
// The builder: a validated scenario tree → a simulation with its packer, phases and recorders. Everything a
// run will need is checked here, before anything runs, so `rockdem check` and `rockdem run` fail alike.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "framework/build_context.hpp"
#include "framework/contact_model.hpp"
#include "framework/file_io.hpp"
#include "framework/packer.hpp"
#include "framework/phase.hpp"
#include "framework/recorder.hpp"
#include "framework/registry.hpp"

namespace rockdem {

struct RunOptions {
  std::string out_dir;  // empty: write nothing (bench)
  bool quiet = false;
  int threads = 1;
  // The folder that keeps specimens built by other scenarios (`packer: load, scenario: ...`), one entry each;
  // default: default_specimen_cache() (locations.hpp).
  std::string specimen_cache;
};

struct RunResult {
  std::string run_dir;
  double phase_seconds = 0;  // wall time of the phases after packing
  uint64_t phase_steps = 0;
  size_t particles = 0, contacts = 0;
  std::vector<PhaseOutcome> phases;
  std::array<StageTime, 4> stages{};
  uint64_t pair_steps = 0;  // candidate pairs evaluated during the phases, summed over steps
  double script_seconds = 0;  // wall time of phase scripts
  Measures final;  // measurements of the final state (for comparing a benchmark's physics with a peer's)
};

// The specimen builder the scenario builder offers its components (`packer: load, scenario: ...`).
const SpecimenBuilder& scenario_specimen_builder();

class Scenario {
 public:
  static Scenario build(ConfigNode root, bool unsafe_lua = false);
  std::string resolved_yaml() const;
  RunResult run(const RunOptions& options);  // throws SimulationError on failure, after saving what it has
  // Continues the run in options.out_dir from its checkpoint.h5, to the same result as an uninterrupted run.
  RunResult resume(const RunOptions& options);

  const std::string& name() const { return name_; }
  // The lab figures its `targets:` names, found as a law file is (locations.hpp); empty when it names none.
  const std::string& targets_file() const { return targets_file_; }
  // The walls the scenario ends with (the packer's, less those a remove_walls took away) and the groups it fills.
  std::vector<std::string> final_walls() const;
  std::vector<std::string> filled_groups() const { return *ctx_.groups_filled; }
  // The state files its phases save (save_specimen).
  std::vector<std::string> saved_files() const;
  Simulation& simulation() { return *sim_; }
  // Bytes its specimen needs, as estimated before it is built (0: not known in advance, a loaded specimen).
  double memory_estimate() const;

 private:
  ConfigNode root_;
  std::string name_;
  std::string targets_file_;
  BuildContext ctx_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<Packer> packer_;
  std::unique_ptr<ContactModel> packing_contacts_;  // used while the packer runs, when the scenario asks
  std::vector<Phase> phases_;
  std::vector<std::unique_ptr<Recorder>> recorders_;
  std::vector<std::string> user_columns_;  // declared by phase scripts, recorded in series.csv
  uint64_t checkpoint_every_ = 0;
  FolderLock lock_;  // held on the run folder while the run writes to it
  RunResult run_from(const RunOptions& options, bool resuming);
};

// The tables of the scenario's own blocks, for validation and for `rockdem list`.
// Keys every scenario file has, YAML run or contact test alike.
ParamTable common_top_table();
ParamTable scenario_table();
ParamTable material_table();
ParamTable integration_table();
ParamTable neighbor_table();
ParamTable phase_table();
ParamTable checkpoint_table();
ParamTable lua_phase_table();

}  // namespace rockdem
