#include "framework/cli/engine.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/locations.hpp"

namespace rockdem {

namespace fs = std::filesystem;

namespace {

// A command's standard output (its stderr, where sites print notices, kept apart), and its exit status.
struct Captured {
  std::string out, err;
  int code = 0;
};
Captured capture(const std::string& command) {
  Captured c;
  char err_path[] = "/tmp/rockdem_cmd_XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd >= 0) close(fd);
  FILE* pipe = popen((command + " 2>" + err_path).c_str(), "r");
  if (!pipe) throw SimulationError("cannot run `" + command + "`");
  char buf[4096];
  size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) c.out.append(buf, got);
  const int status = pclose(pipe);
  c.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::getline(err, c.err);
  fs::remove(err_path);
  return c;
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
  const Captured c = capture("scontrol show job " + job + "_" + std::to_string(task));
  if (c.code != 0) return "unknown to Slurm (" + c.err + ")";
  std::string state = "?", exit = "?";
  std::istringstream in(c.out);
  for (std::string word; in >> word;) {
    if (word.starts_with("JobState=")) state = word.substr(9);
    if (word.starts_with("ExitCode=")) exit = word.substr(9);
  }
  return "Slurm state " + state + ", exit code " + exit;
}

// The task's result from its exit file ("status milliseconds"), false when it has not written one.
bool read_exit(const std::string& path, const ChildRun& run, ChildResult& r) {
  std::ifstream in(path);
  if (!(in >> r.exit_code)) return false;
  double ms = 0;
  in >> ms;
  r.wall_seconds = 1e-3 * ms;
  r.cpu_seconds = std::nan("");  // not measured per task without accounting
  if (r.exit_code != 0) r.error = error_of(run.log, r.exit_code);
  return true;
}

void run_slurm(const std::vector<ChildRun>& runs, const EngineOptions& e,
               const std::function<void(size_t, const ChildResult&)>& finished) {
  const std::string dir = fs::absolute(e.work_dir).string();
  fs::create_directories(dir);
  // An array an earlier, killed invocation submitted may still be running into the same folders.
  std::ifstream earlier(dir + "/job_id");
  std::string old;
  if (earlier >> old) {
    const Captured q = capture("squeue -h -j " + old + " -o %i");
    if (q.code == 0 && q.out.find_first_not_of(" \n") != std::string::npos)
      throw SimulationError("the Slurm job array " + old + " an earlier run submitted for " + dir +
                            " is still queued or running: wait for it to end, or `scancel " + old + "`, then run again");
  }
  const std::string self = executable_path().string();
  // One file of arguments per task, one per line: no quoting survives every shell, a line does.
  for (size_t k = 0; k < runs.size(); ++k) {
    std::string args;
    for (const auto& a : runs[k].args) {
      if (a.find('\n') != std::string::npos) throw ConfigError("a run argument holds a line break: " + a);
      args += a + "\n";
    }
    write_whole(dir + "/task-" + std::to_string(k) + ".args", args);
    // Where the run's stderr goes when the caller reads it (a calibration's seed runs); else the task's log.
    if (!runs[k].output.empty()) write_whole(dir + "/task-" + std::to_string(k) + ".stderr", runs[k].output + "\n");
    fs::remove(dir + "/task-" + std::to_string(k) + ".exit");
  }
  // The memory a task asks for: the caller's figure, at least 512 MB (a run's own needs beside its specimen).
  const double memory_mb = std::max(e.slurm.memory_mb, 512.0);
  std::ostringstream script;
  script << "#!/bin/bash\n#SBATCH --job-name=rockdem\n#SBATCH --array=0-" << runs.size() - 1
         << "\n#SBATCH --cpus-per-task=1\n#SBATCH --mem=" << std::llround(memory_mb) << "M\n#SBATCH --time=" << e.slurm.time
         << "\n#SBATCH --output=" << quoted(dir + "/task-%a.out") << "\n";
  if (!e.slurm.partition.empty()) script << "#SBATCH --partition=" << e.slurm.partition << "\n";
  if (!e.slurm.account.empty()) script << "#SBATCH --account=" << e.slurm.account << "\n";
  for (const auto& o : e.slurm.options) script << "#SBATCH " << o << "\n";
  script << "# Written by rockdem: each task runs one point of the batch with the arguments in its .args file, then\n"
            "# leaves its exit status and wall time in its .exit file, which is how rockdem learns how it ended.\n"
            "task=" << quoted(dir) << "/task-${SLURM_ARRAY_TASK_ID}\nmapfile -t args < \"$task.args\"\nerr=/dev/stderr\n"
            "[ -f \"$task.stderr\" ] && err=$(head -n 1 \"$task.stderr\")\nstart=$(date +%s%N)\n"
         << quoted(self) << " \"${args[@]}\" 2>\"$err\"\ncode=$?\n"
            "echo \"$code $(( ($(date +%s%N) - start) / 1000000 ))\" > \"$task.exit.part\" && mv \"$task.exit.part\" \"$task.exit\"\n"
            "exit $code\n";
  write_whole(dir + "/job.sh", script.str());
  const Captured sub = capture("sbatch --parsable " + quoted(dir + "/job.sh"));
  const std::string job = sub.out.substr(0, sub.out.find_first_of(";\n"));
  if (sub.code != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
    throw SimulationError("sbatch refused the job array (" + dir + "/job.sh): " + (sub.err.empty() ? sub.out : sub.err));
  write_whole(dir + "/job_id", job + "\n");
  if (!e.quiet) std::fprintf(stderr, "slurm: job array %s, %zu tasks (script %s/job.sh)\n", job.c_str(), runs.size(), dir.c_str());
  // Each task is reported as soon as its exit file appears, so that a sweep killed while the array runs keeps
  // what has ended. squeue until the array has left the queue: sbatch --wait returns late.
  std::vector<bool> reported(runs.size(), false);
  size_t ended = 0;
  auto collect = [&] {
    for (size_t k = 0; k < runs.size(); ++k) {
      ChildResult r;
      if (!reported[k] && read_exit(dir + "/task-" + std::to_string(k) + ".exit", runs[k], r)) {
        reported[k] = true;
        ++ended;
        finished(k, r);
      }
    }
  };
  int failures = 0;
  for (;;) {
    collect();
    const Captured q = capture("squeue -h -r -j " + job + " -o %i");
    // squeue forgets an array the moment it ends; "Invalid job id" then means the same.
    if (q.code == 0 && q.out.find_first_not_of(" \n") == std::string::npos) break;
    if (q.code != 0 && q.err.find("Invalid job id") != std::string::npos) break;
    if (q.code != 0 && ++failures > 10)
      throw SimulationError("squeue failed 10 times for job " + job + " (" + q.err + "); its tasks may still run: see " + dir);
    if (q.code == 0) failures = 0;
    std::this_thread::sleep_for(std::chrono::duration<double>(e.slurm.poll_seconds));
  }
  // A shared file system may show a task's last file a little after the controller has seen it end.
  for (int wait = 0; wait < 20 && ended < runs.size(); ++wait) {
    collect();
    if (ended < runs.size()) std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (reported[k]) continue;
    ChildResult r;
    r.exit_code = -1;
    r.cpu_seconds = std::nan("");
    r.error = "the task ended without its exit file: " + slurm_state(job, k) + " (task log " + dir + "/task-" + std::to_string(k) + ".out)";
    finished(k, r);
  }
  if (!e.quiet) std::fprintf(stderr, "slurm: job array %s done, %zu of %zu tasks ended with an exit file\n", job.c_str(), ended, runs.size());
  fs::remove(dir + "/job_id");
}

}  // namespace

std::string shared_specimen_cache(const std::string& out_dir, const std::string& given) {
  return given.empty() ? (fs::path(out_dir) / "specimens").string() : given;
}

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
