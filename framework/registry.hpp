#pragma once
// The component registry: kind + name → parameter table, factory and what the engine needs to know of the
// component. Components register themselves in one register function per folder (called from Catalog::get),
// not through static initialisers, which linkers drop from static libraries. This header names the
// interfaces; a component includes the parts of the engine it uses itself.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/build_context.hpp"
#include "framework/config.hpp"

namespace rockdem {

class Packer;
class ContactModel;
class Controller;
class Recorder;
class Modifier;

struct NoInfo {};

// What the engine knows of a contact law without instantiating it.
struct ContactLawInfo {
  bool has_bonds = false;  // a bond installer may bond with it
  // The physical bounds a validated parameter block breaks (empty: admissible; unset: the law has none).
  std::function<std::vector<Violation>(const Params&, double thickness)> admissibility;
};

// A setting a phase script may change while the controller runs (`run.set(kind, name, value)`): its unit and
// range are in the table, so a script's value is validated like a scenario's.
struct ControllerInfo {
  ParamTable settings;
  // Whether the setting may be limited to some of the controller's walls.
  bool per_wall = true;
};

struct ModifierInfo {
  bool needs_bonds = false;  // only a law with bonds can run it (a bond installer)
};

template <class Factory, class Info = NoInfo>
struct Registry {
  struct Entry {
    std::string name, summary;
    ParamTable table;
    Factory make;
    Info info{};
  };
  std::vector<Entry> entries;
  void add(Entry e) { entries.push_back(std::move(e)); }
  const Entry* find(const std::string& name) const {
    for (const auto& e : entries)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::string names() const { return names_if([](const Entry&) { return true; }); }
  template <class Pred>
  std::string names_if(Pred keep) const {
    std::string s;
    for (const auto& e : entries)
      if (keep(e)) s += (s.empty() ? "" : ", ") + e.name;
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

// The bounds a bond set breaks, with `where` ("contact_law") prefixed to each key. A set that breaks one and
// does not state `admissible: false` is bad input, naming the first key and its bound.
std::vector<Violation> check_admissible(const ContactLawInfo& law, const Params& block, double thickness, const std::string& where);

struct Catalog {
  Registry<PackerFactory> packers;
  Registry<ContactLawFactory, ContactLawInfo> contact_laws;
  Registry<ControllerFactory, ControllerInfo> controllers;
  Registry<RecorderFactory> recorders;
  Registry<ModifierFactory, ModifierInfo> modifiers;
  static const Catalog& get();
};

// One per folder.
void register_contact_laws(Catalog& c);
void register_packers(Catalog& c);
void register_controllers(Catalog& c);
void register_recorders(Catalog& c);
void register_modifiers(Catalog& c);

}  // namespace rockdem
