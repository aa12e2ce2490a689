#pragma once
// A suite runs several lab tests of one law on one specimen (a suite file: `suite:` at the top) and writes one
// table of macro properties beside the lab targets: E, ν, UCS, σ_ci/UCS, tensile strengths, the Mohr–Coulomb
// envelope fitted to the compression peaks, σ_c/σ_t. `compare` runs a scenario or a suite once per law on the
// identical specimen and puts the results side by side.
#include <string>
#include <vector>

#include "framework/cli/engine.hpp"

namespace rockdem {

struct SuiteOptions {
  std::string out_dir;                // the suite's folder (one subfolder per test)
  std::vector<std::string> sets;      // --set overrides: `law=...` for the suite, all handed to every test
  std::string specimen_cache;         // default: shared_specimen_cache(out_dir)
  int threads = 1;
  int jobs = 1;                       // tests run at once, each in its own process
  std::string engine = "local";       // or "slurm": each test a task of one job array
  SlurmSettings slurm;
  bool quiet = false;
};

class ParamTable;
// The tables of a suite file and of its tests, for validation and `rockdem list suite`.
ParamTable suite_table();
ParamTable suite_test_table();

// True when the file is a suite (its top level has `suite:`).
bool is_suite_file(const std::string& path);
// True when `path` is a readable YAML file whose top level is a map with `key` (suite, tradeoff, calibrate);
// anything else is left to the scenario loader, which reports it with its cause.
bool is_yaml_with_key(const std::string& path, const char* key);

// Validates the suite and builds every test (nothing runs): ConfigError on the first mistake.
void check_suite(const std::string& path, const std::vector<std::string>& sets);

// Runs every test of the suite, then writes suite.json, suite.md and suite.svg. Returns the folder.
std::string run_suite(const std::string& path, const SuiteOptions& options);

// Runs `path` (a scenario or a suite) once per law into out_dir/<law>/ and writes compare.json, compare.md,
// compare.svg (curves overlaid) and cracks.svg (crack maps side by side) in out_dir.
std::string run_compare(const std::string& path, const std::vector<std::string>& laws, const SuiteOptions& options);

}  // namespace rockdem
