#pragma once
// Runs of `rockdem` as child processes, several at once: a suite's tests, a tradeoff's variants. Separate
// processes share nothing (HDF5 as Debian builds it is not thread-safe), so a run's numbers do not depend on
// what runs beside it; each child's CPU time is measured on its own, so it does not either.
#include <functional>
#include <string>
#include <vector>

namespace rockdem {

struct ChildRun {
  std::vector<std::string> args;  // after the program name: {"run", scenario, "--out", dir, ...}
  std::string log;                // the run's log.txt, read for the error when it fails
  std::string output;             // where the child's stderr goes (default: nowhere)
};

struct ChildResult {
  int exit_code = 0;          // -1: killed by a signal
  double wall_seconds = 0;
  double cpu_seconds = 0;     // user + system time of the child alone
  std::string error;          // the last "error:" line of its log, or the exit status
};

// Runs every child, at most `jobs` at once; `started(k)` and `finished(k, result)` are called in this process
// as children start and end (in the order they end).
void run_children(const std::vector<ChildRun>& runs, int jobs, const std::function<void(size_t)>& started,
                  const std::function<void(size_t, const ChildResult&)>& finished);

}  // namespace rockdem
