#pragma once
// The pieces of `rockdem sweep` shared by its two sources: the sweep file as parsed (sweep_file.cpp) and the
// runs and tables (sweep.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/cli/engine.hpp"
#include "framework/config.hpp"

namespace rockdem::sweep {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Point {
  std::vector<std::string> values;  // one per axis
  uint64_t seed = 1;
  std::string dir;
  std::vector<std::string> sets;
  std::string config_hash;  // of the point's resolved scenario: an edited scenario is not whole any more
};

struct Spec {
  std::string name, description, scenario;
  std::vector<std::string> sets, figures;
  std::vector<Axis> axes;
  bool zip = false;
  std::vector<uint64_t> seeds;
  std::string plot_x, plot_by;
  std::vector<std::string> plot_y;
  std::optional<ConfigNode> axes_node;  // where a point that does not build is blamed
  SlurmSettings slurm;
  bool slurm_memory_given = false;
};

// "15 deg" → (15, "deg"): the number and the unit text after it; false when the text is not a number.
bool split_quantity(const std::string& text, double& value, std::string& unit);

// The sweep file, validated; the command line's --set values are added to its own `set`.
Spec parse(const std::string& path, const std::vector<std::string>& cli_sets);

}  // namespace rockdem::sweep
