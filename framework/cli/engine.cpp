#include "framework/cli/engine.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"

namespace rockdem {

namespace fs = std::filesystem;

namespace {

// A command's standard output, and its exit status.
std::pair<std::string, int> capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw SimulationError("cannot run `" + command + "`");
  char buf[4096];
  size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, got);
  const int status = pclose(pipe);
  return {out, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

// Single quotes for the shell: the task arguments are written to files, but paths go into the job script.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The last "error:" line of a run's log, as the local engine reports it.
std::string error_of(const std::string& log, int code) {
  std::ifstream in(log);
  std::string line, error = "exit status " + std::to_string(code);
  while (std::getline(in, line))
    if (line.find("error:") != std::string::npos) error = line.substr(line.find("error:") + 7);
  return error;
}

// A task's state and exit code from the controller, for a task that ended without writing its exit file
// (cancelled, out of time or memory). Without a database daemon there is no sacct; scontrol keeps finished
// jobs for MinJobAge seconds.
std::string slurm_state(const std::string& job, size_t task) {
  const auto [out, code] = capture("scontrol show job " + job + "_" + std::to_string(task));
  if (code != 0) return "unknown to Slurm (" + out.substr(0, out.find('\n')) + ")";
  std::string state = "?", exit = "?";
  std::istringstream in(out);
  for (std::string word; in >> word;) {
    if (word.starts_with("JobState=")) state = word.substr(9);
    if (word.starts_with("ExitCode=")) exit = word.substr(9);
  }
  return "Slurm state " + state + ", exit code " + exit;
}

void run_slurm(const std::vector<ChildRun>& runs, const EngineOptions& e,
               const std::function<void(size_t, const ChildResult&)>& finished) {
  const std::string dir = fs::absolute(e.work_dir).string();
  fs::create_directories(dir);
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) throw SimulationError("cannot find the rockdem binary (/proc/self/exe) for the Slurm tasks");
  self[len] = 0;
  // One file of arguments per task, one per line: no quoting survives every shell, a line does.
  for (size_t k = 0; k < runs.size(); ++k) {
    std::string args;
    for (const auto& a : runs[k].args) {
      if (a.find('\n') != std::string::npos) throw ConfigError("a run argument holds a line break: " + a);
      args += a + "\n";
    }
    write_whole(dir + "/task-" + std::to_string(k) + ".args", args);
    fs::remove(dir + "/task-" + std::to_string(k) + ".exit");
  }
  std::ostringstream script;
  script << "#!/bin/bash\n#SBATCH --job-name=rockdem\n#SBATCH --array=0-" << runs.size() - 1
         << "\n#SBATCH --cpus-per-task=1\n#SBATCH --mem=" << std::llround(std::max(e.slurm.memory_mb, 1.0)) << "M\n#SBATCH --time="
         << e.slurm.time << "\n#SBATCH --output=" << dir << "/task-%a.out\n";
  if (!e.slurm.partition.empty()) script << "#SBATCH --partition=" << e.slurm.partition << "\n";
  if (!e.slurm.account.empty()) script << "#SBATCH --account=" << e.slurm.account << "\n";
  for (const auto& o : e.slurm.options) script << "#SBATCH " << o << "\n";
  script << "# Written by rockdem: each task runs one point of the batch with the arguments in its .args file, then\n"
            "# leaves its exit status and wall time in its .exit file, which is how rockdem learns how it ended.\n"
            "task=" << dir << "/task-${SLURM_ARRAY_TASK_ID}\nmapfile -t args < \"$task.args\"\nstart=$(date +%s%N)\n"
         << quoted(self) << " \"${args[@]}\"\ncode=$?\n"
            "echo \"$code $(( ($(date +%s%N) - start) / 1000000 ))\" > \"$task.exit.part\" && mv \"$task.exit.part\" \"$task.exit\"\n"
            "exit $code\n";
  write_whole(dir + "/job.sh", script.str());
  const auto [out, code] = capture("sbatch --parsable " + quoted(dir + "/job.sh"));
  if (code != 0) throw SimulationError("sbatch refused the job array (" + dir + "/job.sh): " + out.substr(0, out.find('\n')));
  const std::string job = out.substr(0, out.find_first_of(";\n"));
  if (!e.quiet) std::fprintf(stderr, "slurm: job array %s, %zu tasks (script %s/job.sh)\n", job.c_str(), runs.size(), dir.c_str());
  // squeue until the array has left the queue: sbatch --wait returns late.
  size_t reported = 0;
  for (;;) {
    const auto [queued, qcode] = capture("squeue -h -r -j " + job + " -o %i");
    size_t ended = 0;
    for (size_t k = 0; k < runs.size(); ++k) ended += fs::exists(dir + "/task-" + std::to_string(k) + ".exit");
    if (!e.quiet && ended != reported) {
      std::fprintf(stderr, "slurm: %zu of %zu tasks ended\n", ended, runs.size());
      reported = ended;
    }
    const bool empty = qcode == 0 && queued.find_first_not_of(" \n") == std::string::npos;
    // squeue forgets an array the moment it ends; "Invalid job id" then means the same.
    if (empty || (qcode != 0 && queued.find("Invalid job id") != std::string::npos)) break;
    if (qcode != 0) throw SimulationError("squeue failed for job " + job + ": " + queued.substr(0, queued.find('\n')));
    std::this_thread::sleep_for(std::chrono::duration<double>(e.slurm.poll_seconds));
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    ChildResult r;
    std::ifstream in(dir + "/task-" + std::to_string(k) + ".exit");
    if (in >> r.exit_code) {
      double ms = 0;
      in >> ms;
      r.wall_seconds = 1e-3 * ms;
      if (r.exit_code != 0) r.error = error_of(runs[k].log, r.exit_code);
    } else {
      r.exit_code = -1;
      r.error = "the task ended without its exit file: " + slurm_state(job, k) + " (task log " + dir + "/task-" + std::to_string(k) + ".out)";
    }
    r.cpu_seconds = std::nan("");  // not measured per task without accounting
    finished(k, r);
  }
}

}  // namespace

void run_batch(const std::vector<ChildRun>& runs, const EngineOptions& engine,
               const std::function<void(size_t, const ChildResult&)>& finished, const std::function<void(size_t)>& started) {
  if (runs.empty()) return;
  if (engine.kind == "local") return run_children(runs, engine.jobs, started, finished);
  if (engine.kind == "slurm") {
    if (started)
      for (size_t k = 0; k < runs.size(); ++k) started(k);
    return run_slurm(runs, engine, finished);
  }
  throw ConfigError("--engine " + engine.kind + ": expected local or slurm");
}

}  // namespace rockdem
