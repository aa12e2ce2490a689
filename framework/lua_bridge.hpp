#pragma once
// The Lua bridge (Lua 5.4, C API): scenarios written in Lua, and scripts that drive a phase. Scripts run in a
// sandbox — no os.execute, io, or C modules; `require` finds only Lua files of the project's lua/ folder and
// of the script's own folder — unless the user passes --unsafe-lua.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "framework/phase.hpp"

namespace rockdem::lua {

// Runs a Lua scenario file and converts the table it returns to the same tree a YAML file gives.
// Errors (syntax, runtime, not returning a table) are ConfigErrors with the Lua file and line.
YAML::Node load_scenario(const std::string& path, bool unsafe);

// A phase's script: `update(run)` is called every `every` steps, `begin(run)` once at the start.
struct ScriptSpec {
  std::string path;
  uint64_t every = 100;
  std::vector<std::string> columns;  // user columns the script may record into series.csv
  YAML::Node args;                   // values handed to the script as run.args (quantities in SI)
  bool unsafe = false;
};

std::unique_ptr<PhaseScript> make_phase_script(const ScriptSpec& spec);

}  // namespace rockdem::lua
