#pragma once
// The command line, parsed with CLI11: one subcommand per task, each with its own options and --help, and
// `rockdem --help`, `rockdem --version`. A mistake in the command line is bad input: one line, exit status 2.
#include <string>
#include <vector>

namespace rockdem {

struct Args {
  std::string command, scenario, out;
  std::vector<std::string> laws, free, seeds;
  std::string specimen_cache, targets;
  std::string engine = "local", partition, account;
  int max_evals = 0;
  bool resume = false;
  int jobs = 1;
  std::vector<std::string> sets;
  int threads = 1;
  bool quiet = false, json = false, unsafe_lua = false;
};

// Parses argv; prints the help or the version and exits 0 when asked, exits 2 on a mistake.
Args parse_args(int argc, char** argv);

// A command line that parsed but makes no sense (a sweep file given to `run`): one line naming the command's
// --help, exit status 2.
[[noreturn]] void bad_usage(const std::string& command, const std::string& message);

}  // namespace rockdem
