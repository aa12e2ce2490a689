// `bond_installer`: bonds every pair closer than a gap tolerance (touching and overlapping pairs always),
// optionally only inside a rectangle, when its phase starts. Bonds start stress-free; per-bond strength
// scatter is drawn here, in contact order, from the run's seed.
#include <sstream>

#include "components/analysis/homogeneity.hpp"
#include "components/region.hpp"
#include "framework/errors.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class BondInstaller final : public Modifier {
 public:
  BondInstaller(BondSelection sel, uint64_t seed) : sel_(sel), seed_(seed) {}

  void apply(Simulation& sim) override {
    // Pairs up to the gap must be candidates; a wider skin for this one rebuild makes sure they are.
    if (sel_.gap > 0) sim.rebuild_with_skin(1.01 * sel_.gap);
    Random rng(seed_);
    size_t made = sim.contacts->install_bonds(sim.scene, sel_, rng);
    std::ostringstream os;
    os << "bond_installer: " << made << " bonds (gap below " << sel_.gap << " m)";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "bond installer"; }

 private:
  BondSelection sel_;
  uint64_t seed_;
};

}  // namespace

void register_bond_installer(Catalog& c) {
  ParamTable t;
  t.number("gap", units::length, "bond pairs whose gap is below this (0: touching or overlapping pairs)").def(0.0).min(0);
  t.string_list("groups", "bond only pairs whose two particles are in one of these groups").optional();
  add_region_params(t, "region: bond only pairs with both centres inside;");
  c.modifiers.add({"bond_installer", "bonds pairs within a gap tolerance, optionally inside a region", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     BondSelection sel;
                     // The contact criterion of the floater count and the specimen report, so that a specimen
                     // without floaters by that count gives every disc its bonds; for gap 0 a tiny tolerance keeps
                     // exactly touching pairs (gap = 0 up to rounding) bonded.
                     sel.gap = analysis::contact_tolerance(p.num("gap"));
                     if (p.has("groups"))
                       for (const auto& g : p.list("groups")) sel.groups |= ctx.group_bit(g, p.node("groups"));
                     sel.unbonded_seed = ctx.seed * 1000003ull + 29;
                     if (const std::optional<Region> r = read_region(p)) {
                       sel.region = true;
                       sel.lo = r->lo;
                       sel.hi = r->hi;
                     }
                     // Its own stream of the run's seed, so adding scatter does not change other draws.
                     return std::make_unique<BondInstaller>(sel, ctx.seed * 1000003ull + 17);
                   },
                   {.needs_bonds = true}});
}

}  // namespace rockdem
