#include "framework/cli/processes.hpp"

#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "framework/errors.hpp"

namespace rockdem {

void run_children(const std::vector<ChildRun>& runs, int jobs, const std::function<void(size_t)>& started,
                  const std::function<void(size_t, const ChildResult&)>& finished) {
  using clock = std::chrono::steady_clock;
  // The running binary itself, even if a rebuild has replaced the file since it started: every child of a
  // sweep runs the same code as the first.
  const std::string self = "/proc/self/exe";
  std::map<pid_t, std::pair<size_t, clock::time_point>> running;
  size_t next = 0, done = 0;
  while (done < runs.size()) {
    while (next < runs.size() && running.size() < size_t(std::max(jobs, 1))) {
      std::vector<std::string> args = {self};
      args.insert(args.end(), runs[next].args.begin(), runs[next].args.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (started) started(next);
      const pid_t pid = fork();
      if (pid == 0) {
        // Dies with its parent: a killed sweep or suite leaves no run writing into a folder it will reuse.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() == 1) _exit(127);
        std::freopen(runs[next].output.empty() ? "/dev/null" : runs[next].output.c_str(), "w", stderr);
        execv(self.c_str(), argv.data());
        _exit(127);
      }
      if (pid < 0) throw SimulationError("cannot start a process for " + (runs[next].args.size() > 1 ? runs[next].args[1] : self));
      running[pid] = {next++, clock::now()};
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, 0, &usage);
    if (pid < 0) throw SimulationError("lost track of a child process");
    auto it = running.find(pid);
    if (it == running.end()) continue;
    ChildResult r;
    r.wall_seconds = std::chrono::duration<double>(clock::now() - it->second.second).count();
    r.cpu_seconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (r.exit_code != 0) {
      // The run's log ends with its error.
      std::ifstream log(runs[it->second.first].log);
      std::string line;
      r.error = "exit status " + std::to_string(r.exit_code);
      while (std::getline(log, line))
        if (line.find("error:") != std::string::npos) r.error = line.substr(line.find("error:") + 7);
    }
    const size_t k = it->second.first;
    running.erase(it);
    ++done;
    if (finished) finished(k, r);
  }
}

}  // namespace rockdem
