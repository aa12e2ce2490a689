#pragma once
// Registering a law: the concepts of law.hpp are checked here, so a law that lacks a member fails to build
// with the member named, and the contact loop is compiled for the law (the only place it is instantiated).
#include "contact_laws/law.hpp"
#include "framework/contact_loop.hpp"
#include "framework/registry.hpp"

namespace rockdem {

// A law with bonds must also be a BondLaw (make_bond, Params::scatter).
template <class Law>
concept RegistrableLaw = ContactLaw<Law> && (!Law::has_bonds || BondLaw<Law>);

template <RegistrableLaw Law>
std::unique_ptr<ContactModel> instantiate(const Params& pp, const Params& pw, const BuildContext& ctx) {
  return std::make_unique<ContactForces<Law>>(Law::parse(pp, ctx.thickness), Law::parse(pw, ctx.thickness));
}

// Every law registers the same way: its table, what the engine must know of it, and a factory that
// instantiates the contact loop for it.
// A bond law's table gets `admissible`, and the registry its check: the scenario refuses a set that breaks a
// physical bound unless the set says `admissible: false`.
template <RegistrableLaw Law>
void add_law(Catalog& c) {
  ParamTable t = Law::table();
  ContactLawInfo info{.has_bonds = Law::has_bonds, .admissibility = {}};
  if constexpr (Law::has_bonds) {
    t.boolean("admissible", "false: run a set that breaks a physical bound (contact_laws/README.md §4); the report says so").def(true);
    info.admissibility = [](const Params& p, double thickness) { return Law::admissibility(Law::parse(p, thickness)); };
  }
  c.contact_laws.add({Law::name(), Law::summary, std::move(t), instantiate<Law>, std::move(info)});
}

}  // namespace rockdem
