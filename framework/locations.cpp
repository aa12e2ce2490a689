#include "framework/locations.hpp"

#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "framework/config.hpp"
#include "framework/errors.hpp"

namespace fs = std::filesystem;

namespace rockdem {

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// The build tree names its source folder in a file beside its binaries rather than in a compile definition:
// the installed binary is the same object code, and a source path baked into it would let an install that
// lost its share folder quietly read a source tree that may have moved on. The file is not installed.
std::optional<fs::path> build_tree_data_dir(const fs::path& exe_dir) {
  std::ifstream in(exe_dir / ROCKDEM_BUILD_TREE_MARKER);
  std::string line;
  if (!in || !std::getline(in, line) || line.empty()) return std::nullopt;
  return fs::path(line);
}

}  // namespace

fs::path executable_path() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw SimulationError("cannot find the running program's file (/proc/self/exe): " + ec.message());
  return exe;
}

std::optional<fs::path> find_data_dir() {
  if (const std::string given = env("ROCKDEM_DATA"); !given.empty()) return fs::path(given);
  std::error_code ec;
  const fs::path exe_dir = executable_path().parent_path();
  // A build tree first: its marker is never installed, so it cannot be mistaken for an install, whereas a build
  // folder may well sit beside a share/rockdem (a prefix installed into the build's parent).
  if (auto tree = build_tree_data_dir(exe_dir)) return tree;
  // The installed layout, as GNUInstallDirs placed it relative to the binary: a copied prefix still works.
  if (const fs::path installed = (exe_dir / ROCKDEM_DATA_FROM_BINDIR).lexically_normal(); fs::is_directory(installed, ec))
    return installed;
  return std::nullopt;
}

fs::path data_dir() {
  if (auto d = find_data_dir()) return *d;
  const fs::path exe_dir = executable_path().parent_path();
  throw ConfigError("rockdem cannot find its data folder (scenarios/, lua/): not in " +
                    (exe_dir / ROCKDEM_DATA_FROM_BINDIR).lexically_normal().string() + " nor named by " +
                    (exe_dir / ROCKDEM_BUILD_TREE_MARKER).string() + "; set ROCKDEM_DATA to it");
}

std::string FileSearch::looked_in() const {
  std::string s;
  for (const auto& p : looked) s += (s.empty() ? "" : ", ") + p.string();
  return s;
}

FileSearch find_scenario_file(const fs::path& scenario_dir, const fs::path& relative) {
  FileSearch search;
  std::vector<fs::path> bases;
  if (relative.is_absolute()) {
    search.looked.push_back(relative);
  } else {
    bases.push_back(scenario_dir.empty() ? fs::path(".") : scenario_dir);
    std::error_code ec;
    if (auto data = find_data_dir()) {
      std::vector<fs::path> shipped;
      for (const auto& e : fs::directory_iterator(*data / "scenarios", ec))
        if (e.is_directory(ec)) shipped.push_back(e.path());
      std::sort(shipped.begin(), shipped.end());
      bases.insert(bases.end(), shipped.begin(), shipped.end());
    }
    const std::string path_var = env("ROCKDEM_PATH");
    for (size_t start = 0; start <= path_var.size();) {
      const size_t end = std::min(path_var.find(':', start), path_var.size());
      if (end > start) bases.push_back(path_var.substr(start, end - start));
      start = end + 1;
    }
    // The scenario's own folder is often a shipped one: each place is looked in once.
    std::vector<fs::path> seen;
    for (const auto& b : bases) {
      const fs::path candidate = (b / relative).lexically_normal();
      const fs::path absolute = fs::absolute(candidate, ec).lexically_normal();
      if (std::find(seen.begin(), seen.end(), absolute) != seen.end()) continue;
      seen.push_back(absolute);
      search.looked.push_back(candidate);
    }
  }
  for (const auto& candidate : search.looked) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      search.found = candidate;
      break;
    }
  }
  return search;
}

std::string scenario_file_or_fail(const ConfigNode& at, const fs::path& scenario_dir, const std::string& what) {
  const std::string name = at.as_string();
  const FileSearch search = find_scenario_file(scenario_dir, name);
  if (search.found.empty()) at.fail("no " + what + " " + name + "; looked in " + search.looked_in());
  return search.found.string();
}

fs::path law_file_name(const std::string& name) {
  return name.find('/') != std::string::npos || name.ends_with(".yaml") ? fs::path(name) : fs::path("laws") / (name + ".yaml");
}

std::string missing_law_message(const std::string& name, const FileSearch& search) {
  std::vector<std::string> names;
  for (const auto& candidate : search.looked) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(candidate.parent_path(), ec))
      if (e.path().extension() == ".yaml" && e.path().parent_path().filename() == "laws") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  return "no law file " + law_file_name(name).string() + "; looked in " + search.looked_in() +
         (known.empty() ? "" : "; expected one of: " + known);
}

std::string default_specimen_cache() {
  if (std::string given = env("ROCKDEM_SPECIMEN_CACHE"); !given.empty()) return given;
  // The XDG base-directory rules: a relative XDG_CACHE_HOME is to be ignored.
  if (const std::string xdg = env("XDG_CACHE_HOME"); !xdg.empty() && fs::path(xdg).is_absolute())
    return (fs::path(xdg) / "rockdem" / "specimens").string();
  std::string home = env("HOME");
  if (home.empty())
    if (const passwd* pw = getpwuid(getuid()); pw && pw->pw_dir) home = pw->pw_dir;
  std::error_code ec;
  if (!home.empty() && fs::is_directory(home, ec)) return (fs::path(home) / ".cache" / "rockdem" / "specimens").string();
  // A service account or a container without a home: the machine's temporary folder, one per user.
  const fs::path tmp = fs::temp_directory_path(ec);
  return ((ec ? fs::path("/tmp") : tmp) / ("rockdem-" + std::to_string(getuid())) / "specimens").string();
}

}  // namespace rockdem
