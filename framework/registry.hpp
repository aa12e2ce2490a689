#pragma once
// The component registry: kind + name → parameter table and factory. Components register themselves in one
// register function per folder (called from Catalog::get), not through static initialisers, which linkers
// drop from static libraries.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/config.hpp"
#include "framework/contact_model.hpp"
#include "framework/controller.hpp"
#include "framework/material.hpp"
#include "framework/modifier.hpp"
#include "framework/progress.hpp"
#include "framework/recorder.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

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
  // Folder where specimens built by other scenarios are kept and reused (set when the run starts).
  std::shared_ptr<std::string> specimen_cache = std::make_shared<std::string>();
};

class Packer {
 public:
  virtual ~Packer() = default;
  // Fills sim.scene with particles and walls; may run phases of its own (e.g. consolidation).
  virtual void pack(Simulation& sim, const BuildContext& ctx, Progress* progress) = 0;
  virtual std::string describe() const = 0;
  // Names of the walls it will create, so controllers can be checked before anything runs.
  virtual std::vector<std::string> wall_names() const = 0;
  // Whether it moves particles with the contact law (then a scenario's packing_contact_law applies).
  virtual bool runs_dynamics() const { return false; }
};

template <class Factory>
struct Registry {
  struct Entry {
    std::string name, summary;
    ParamTable table;
    Factory make;
  };
  std::vector<Entry> entries;
  void add(Entry e) { entries.push_back(std::move(e)); }
  const Entry* find(const std::string& name) const {
    for (const auto& e : entries)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::string names() const {
    std::string s;
    for (const auto& e : entries) s += (s.empty() ? "" : ", ") + e.name;
    return s;
  }
};

using PackerFactory = std::function<std::unique_ptr<Packer>(const Params&, const BuildContext&)>;
// Particle–particle and particle–wall parameter blocks (the wall block inherits what it does not override).
using ContactLawFactory =
    std::function<std::unique_ptr<ContactModel>(const Params& pp, const Params& pw, const BuildContext&)>;
using ControllerFactory = std::function<std::unique_ptr<Controller>(const Params&, const BuildContext&)>;
using RecorderFactory = std::function<std::unique_ptr<Recorder>(const Params&, const BuildContext&)>;
using ModifierFactory = std::function<std::unique_ptr<Modifier>(const Params&, const BuildContext&)>;

struct Catalog {
  Registry<PackerFactory> packers;
  Registry<ContactLawFactory> contact_laws;
  Registry<ControllerFactory> controllers;
  Registry<RecorderFactory> recorders;
  Registry<ModifierFactory> modifiers;
  static const Catalog& get();
};

// One per folder.
void register_contact_laws(Catalog& c);
void register_packers(Catalog& c);
void register_controllers(Catalog& c);
void register_recorders(Catalog& c);
void register_modifiers(Catalog& c);

}  // namespace rockdem
