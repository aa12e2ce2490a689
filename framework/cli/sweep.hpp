#pragma once
// `rockdem sweep FILE`: one scenario over a table of values of any --set key (lists or ranges; their product
// or their zip) and over seeds. Every point runs in its own folder as a child process; sweep.csv holds every
// point's report figures, sweep.md their mean and spread over the seeds, sweep.svg a chosen figure against a
// chosen key. A sweep resumes: a point whose folder is whole (it ran to the end) is not run again, and a
// point that failed is run again.
#include <string>
#include <vector>

#include "framework/cli/engine.hpp"

namespace rockdem {

class ParamTable;
ParamTable sweep_table();
ParamTable sweep_axis_table();
ParamTable sweep_plot_table();
ParamTable sweep_slurm_table();

bool is_sweep_file(const std::string& path);

struct SweepOptions {
  std::string out_dir;
  std::vector<std::string> sets;  // handed to every run
  std::string engine = "local";   // local or slurm
  int jobs = 1;                   // local: runs at once
  SlurmSettings slurm;            // from the command line: a partition or account given overrides the file's
  bool quiet = false;
  int threads = 1;                // each run's contact-loop threads
  std::string specimen_cache;     // default: shared_specimen_cache(out_dir)
};

// Validates the file and builds the first point's scenario (nothing runs): ConfigError on the first mistake.
void check_sweep(const std::string& path, const std::vector<std::string>& sets);

// Runs the points not yet whole and writes sweep.csv, sweep.md, sweep.json and sweep.svg. Returns the folder.
std::string run_sweep(const std::string& path, const SweepOptions& options);

}  // namespace rockdem
