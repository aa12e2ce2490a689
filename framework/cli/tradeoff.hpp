#pragma once
// `rockdem tradeoff FILE`: what each setting that trades accuracy for speed costs in accuracy. A tradeoff
// file names a scenario or a suite, the seeds, a reference (tight settings) and variants of one setting at a
// time; every run goes to its own folder as a child process. The table gives, per variant, the CPU time and
// steps against the error of every reported figure relative to the reference (paired by seed, mean and
// standard error), the quasi-static indicators, the Pareto front, and the settings recommended for the
// file's tolerance, which are then run together to check them.
#include <string>
#include <vector>

namespace rockdem {

class ParamTable;
ParamTable tradeoff_table();
ParamTable tradeoff_variant_table();

bool is_tradeoff_file(const std::string& path);

struct TradeoffOptions {
  std::string out_dir;
  std::vector<std::string> sets;  // handed to every run
  int jobs = 1;
  bool quiet = false;
  int threads = 1;             // each run's contact-loop threads (the speed figures are at this count)
  std::string specimen_cache;  // default: shared_specimen_cache(out_dir)
};

// Validates the file and builds the reference run (nothing runs): ConfigError on the first mistake.
void check_tradeoff(const std::string& path, const std::vector<std::string>& sets);

// Runs everything and writes tradeoff.md, tradeoff.json, tradeoff.csv and tradeoff.svg. Returns the folder.
std::string run_tradeoff(const std::string& path, const TradeoffOptions& options);

}  // namespace rockdem
