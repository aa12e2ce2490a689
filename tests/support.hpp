#pragma once
// Helpers shared by the tests: build laws and scenarios from YAML text, run the command line.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "framework/errors.hpp"
#include "framework/hdf5_io.hpp"
#include "framework/registry.hpp"
#include "framework/scenario.hpp"

namespace rockdem::test {

inline ConfigNode yaml(const std::string& text, const std::string& label = "test.yaml") {
  return ConfigTree::from_yaml(YAML::Load(text), label);
}

// A contact model of the named law, with the same parameters for walls.
inline std::unique_ptr<ContactModel> make_law(const std::string& name, const std::string& params, double thickness = 1) {
  const auto* e = Catalog::get().contact_laws.find(name);
  BuildContext ctx;
  ctx.thickness = thickness;
  return e->make(e->table.read(yaml(params)), e->table.read(yaml(params)), ctx);
}

struct CliResult {
  int status;
  std::string output;  // stdout and stderr
};

// `env` is put before the command ("NAME=value"); `rockdem` false runs `args` as a command of its own.
inline CliResult run_cli(const std::string& args, const std::string& env = "", bool rockdem = true) {
  std::string cmd = env + (env.empty() ? "" : " ") + (rockdem ? std::string(ROCKDEM_BINARY) + " " : "") + args + " 2>&1";
  CliResult r{0, ""};
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Starts `rockdem ARGS --out OUT` in the background and kills it (SIGKILL: no chance to tidy up) once it has
// written a checkpoint in phase `phase`. Status 0, or negative with what went wrong.
CliResult kill_in_phase(const std::string& args, const std::string& out, int phase);
// The same, then resumes it. Returns the resume's result.
CliResult kill_in_phase_then_resume(const std::string& args, const std::string& out, int phase);

// The state a run saved (run.h5, a checkpoint): positions, velocities, the step and time. The law only has to
// accept the file's contact state, so any will do.
inline Scene load_saved_scene(const std::string& path) {
  Simulation sim;
  sim.contacts = make_law("linear", "{kn: 1.0e5}");
  std::string note;
  load_state(path, sim, note);
  return std::move(sim.scene);
}

// Per process: CTest runs test cases in parallel processes, each must have its own folders.
inline std::string temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("rockdem_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

// Columns of a series.csv by header name (unit suffix included, e.g. "axial_strain[-]").
struct Series {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int col(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return int(k);
    throw std::runtime_error("no column " + name);
  }
  double num(size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
};

inline Series read_series(const std::string& path) {
  Series s;
  std::ifstream in(path);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (first) s.header = cells;
    else s.rows.push_back(cells);
    first = false;
  }
  return s;
}

// The run is this process's own child (forked, then exec'd through the shell), so its PID cannot be reused by
// another process before it is reaped here: the SIGKILL can only hit the run.
inline CliResult kill_in_phase(const std::string& args, const std::string& out, int phase) {
  const std::string cmd = "exec " + std::string(ROCKDEM_BINARY) + " " + args + " --quiet --out " + out + " > /dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool reached = false, ended = false;
  for (int k = 0; k < 6000 && !reached && !ended && pid > 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    try {
      if (std::filesystem::exists(out + "/checkpoint.h5")) reached = read_progress(out + "/checkpoint.h5").at("phase") == phase;
    } catch (...) {
    }
    ended = waitpid(pid, nullptr, WNOHANG) == pid;
  }
  if (pid > 0 && !ended) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  if (!reached) return {-2, "the run never wrote a checkpoint in phase " + std::to_string(phase) + (ended ? " (it ended first)" : "")};
  if (std::filesystem::exists(out + "/series.csv")) return {-3, "the killed run left a series.csv"};
  return {0, ""};
}

inline CliResult kill_in_phase_then_resume(const std::string& args, const std::string& out, int phase) {
  CliResult killed = kill_in_phase(args, out, phase);
  return killed.status != 0 ? killed : run_cli("resume " + out + " --quiet");
}

}  // namespace rockdem::test
