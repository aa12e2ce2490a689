#pragma once
// What every component factory is handed while a scenario is built: the scenario's thickness, material,
// folder and seed, the named particle groups, and the specimen builder.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/config.hpp"
#include "framework/material.hpp"

namespace rockdem {

class Logger;

// A specimen built by another scenario (`packer: load, scenario: ...`): what that scenario will leave, known
// before anything runs, and where its specimen is cached.
struct SpecimenPlan {
  std::string scenario_path, state, name;
  std::string config_hash;        // of the builder's resolved configuration: names its cache entry
  std::vector<std::string> sets;  // vars handed to the builder, as --set vars.NAME=value
  std::vector<std::string> walls, groups;  // the walls it ends with, the groups it fills
  std::vector<std::string> saved;          // the state files its phases save
};

// The interface the scenario builder offers to components that need another scenario's specimen, so that
// a packer never calls the builder that built it.
class SpecimenBuilder {
 public:
  virtual ~SpecimenBuilder() = default;
  // Builds (validates, does not run) the scenario that is to save `state`: a ConfigError on a mistake in it.
  virtual SpecimenPlan plan(const std::string& scenario_path, const std::vector<std::string>& sets,
                            const std::string& state) const = 0;
  // The specimen's file under the cache folder, built the first time (whole or absent).
  virtual std::string build(const SpecimenPlan& plan, const std::string& cache, int threads, bool show_progress,
                            Logger& log) const = 0;
};

struct BuildContext {
  double thickness = 1;
  Material material;
  std::string scenario_dir;  // relative file names in a scenario are relative to its folder
  uint64_t seed = 1;
  // Named particle groups, one bit each, numbered in the order a scenario first names them. Shared so that
  // a group modifier and the components that filter by group agree on the bit.
  std::shared_ptr<std::vector<std::string>> groups = std::make_shared<std::vector<std::string>>();
  // Where each group was first named, and which groups something actually fills (a group modifier, or a
  // loaded specimen): a filter on a group nothing fills is a mistake worth an error.
  std::shared_ptr<std::map<std::string, ConfigNode>> group_first_use = std::make_shared<std::map<std::string, ConfigNode>>();
  std::shared_ptr<std::vector<std::string>> groups_filled = std::make_shared<std::vector<std::string>>();
  uint64_t group_bit(const std::string& name, const ConfigNode& where) const;
  // Names of the closed flaws the scenario's flaw modifiers cut, which group_contact_law blocks may name.
  std::shared_ptr<std::vector<std::string>> closed_flaws = std::make_shared<std::vector<std::string>>();
  std::shared_ptr<std::vector<std::string>> flaw_names = std::make_shared<std::vector<std::string>>();  // every flaw's
  // Folder where specimens built by other scenarios are kept and reused (set when the run starts).
  std::shared_ptr<std::string> specimen_cache = std::make_shared<std::string>();
  const SpecimenBuilder* specimens = nullptr;
  // A file name given in the scenario, relative to the scenario's folder.
  std::string relative_path(const std::string& name) const {
    return (name.starts_with("/") || scenario_dir.empty()) ? name : scenario_dir + "/" + name;
  }
};

}  // namespace rockdem
