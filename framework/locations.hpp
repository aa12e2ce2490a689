#pragma once
// Where rockdem finds the files it ships (the scenarios with their law and target files, the Lua library) and
// where it keeps the specimens it builds. The engine and the command line both ask here, so an installed
// program, a build tree and a copied prefix differ in one place only.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rockdem {

class ConfigNode;

// The running program's own file (/proc/self/exe).
std::filesystem::path executable_path();

// The folder that holds scenarios/ and lua/: $ROCKDEM_DATA when set; else, beside the executable, the
// installed share folder (BINDIR/../share/rockdem); else the source folder a build tree names in the file
// rockdem-data-dir next to its binaries. Empty when none exists.
std::optional<std::filesystem::path> find_data_dir();
// The same, or a ConfigError saying where it looked and that ROCKDEM_DATA names the folder.
std::filesystem::path data_dir();

// A file a scenario names relative to its folder (a law file `laws/NAME.yaml`, a targets file): the first of
// scenario_dir/relative, data_dir()/scenarios/*/relative (the shipped folders, by name), DIR/relative for each
// folder of $ROCKDEM_PATH (colon-separated). An absolute name is only itself.
struct FileSearch {
  std::filesystem::path found;                // empty: in none of them
  std::vector<std::filesystem::path> looked;  // every candidate, in the order tried
  std::string looked_in() const;              // "a, b, c" for the error
};
FileSearch find_scenario_file(const std::filesystem::path& scenario_dir, const std::filesystem::path& relative);
// The same for the value of `at`; a miss fails at `at` ("no <what> NAME; looked in ...").
std::string scenario_file_or_fail(const ConfigNode& at, const std::filesystem::path& scenario_dir, const std::string& what);

// The file `law: NAME` names: NAME itself when it is a path (it has a / or ends in .yaml), else laws/NAME.yaml.
std::filesystem::path law_file_name(const std::string& name);
// "no law file laws/NAME.yaml; looked in ...; expected one of: ..." (every law in the folders looked in).
std::string missing_law_message(const std::string& name, const FileSearch& search);

// Where a run keeps built specimens when not told: $ROCKDEM_SPECIMEN_CACHE, else $XDG_CACHE_HOME/rockdem/specimens,
// else ~/.cache/rockdem/specimens (HOME, or the user's home in the password database), else
// TMPDIR/rockdem-UID/specimens on a machine that gives the user no home.
std::string default_specimen_cache();

}  // namespace rockdem
