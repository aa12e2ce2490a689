#pragma once
// `rockdem calibrate FILE`: a bounded derivative-free search (NLopt) over a few parameters of a suite, run
// for several seeds at every point, for the parameter set whose figures (seed means) come closest to the lab
// targets within their bands while meeting the file's constraints (σ_cd/UCS, the tangent modulus ratio, the
// bond breakage before the half peak, admissibility). Every point is a folder of suite runs (one per seed);
// state.json caches the points, so a rerun on the same folder continues without running them again.
#include <string>
#include <vector>

#include "framework/cli/engine.hpp"

namespace rockdem {

class ParamTable;
ParamTable calibrate_table();
ParamTable calibrate_free_table();
ParamTable calibrate_figure_table();
ParamTable calibrate_constraint_table();

bool is_calibrate_file(const std::string& path);

struct CalibrateOptions {
  std::string out_dir;            // default runs/NAME (a new folder, or the existing one with --resume)
  std::vector<std::string> sets;  // handed to every run
  int jobs = 1;                   // suite runs (seeds) at once, each its own process
  std::string engine = "local";   // or "slurm": each suite run a task of one job array
  SlurmSettings slurm;
  bool resume = false;
  bool quiet = false;
  int threads = 1;                // each suite run's contact-loop threads
  std::string specimen_cache;     // default: shared_specimen_cache(out_dir)
  int max_evals = 0;              // > 0 overrides the file's
  // The short form: `rockdem calibrate SUITE --targets FILE --free key=lo:hi[:log],...`.
  std::string targets;
  std::vector<std::string> free;
  std::vector<std::string> seeds;
};

// Validates the file (or the short form) and every suite run it implies at both ends of every range.
void check_calibrate(const std::string& path, const CalibrateOptions& options);

// Runs the search and writes calibrate.log, calibrate.csv, state.json, result.md, result.yaml and
// convergence.svg in the calibrate folder. Returns the folder.
std::string run_calibrate(const std::string& path, const CalibrateOptions& options);

}  // namespace rockdem
