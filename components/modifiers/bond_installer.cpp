// `bond_installer`: bonds every pair closer than a gap tolerance (touching and overlapping pairs always), or
// within an interaction range γ·(r_i + r_j) of centre distance (Scholtès & Donzé 2013), optionally only inside a
// rectangle, when its phase starts. Bonds start stress-free; per-bond strength
// scatter is drawn here, in contact order, from the run's seed.
#include <algorithm>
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
    const Particles& p = sim.scene.particles;
    double r_max = 0;
    for (size_t i = 0; i < p.size(); ++i) r_max = std::max(r_max, p.radius[i]);
    // Pairs up to the gap must be candidates; a wider skin for this one rebuild makes sure they are.
    const double reach = std::max(sel_.gap, (sel_.range - 1) * 2 * r_max);
    if (reach > 0) sim.rebuild_with_skin(1.01 * reach);
    Random rng(seed_);
    size_t made = sim.contacts->install_bonds(sim.scene, sel_, rng);
    std::ostringstream os;
    os << "bond_installer: " << made << " bonds (gap below " << sel_.gap << " m";
    if (sel_.range > 1) {
      // The bounds of contact_laws/README.md §4 are for a strip of no length: say how many bonds bridge more than
      // the contact tolerance, and how long the longest strip is against the pair's mean radius.
      const ContactProbe& probe = sim.contacts->probe();
      size_t bridging = 0;
      double longest = 0;
      for (size_t c = 0; c < probe.pair_count(); ++c) {
        if (probe.pair_status(c) != bonded) continue;
        const auto [i, j] = probe.pair_particles(c);
        const double gap = (p.pos[j] - p.pos[i]).norm() - p.radius[i] - p.radius[j];
        if (gap < sel_.gap) continue;
        ++bridging;
        longest = std::max(longest, gap / (0.5 * (p.radius[i] + p.radius[j])));
      }
      os << ", or centre distance within " << sel_.range << " (r_i + r_j)); " << bridging
         << " of them bridge a wider gap, the longest " << longest << " mean radii";
    } else {
      os << ")";
    }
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
  t.number("interaction_range", units::none,
           "also bond pairs whose centre distance is at most this times r_i + r_j (1: off; Scholtès & Donzé 2013)")
      .def(1.0)
      .min(1)
      .max(2);
  t.string_list("groups", "bond only pairs whose two particles are in one of these groups").optional();
  add_region_params(t, "region: bond only pairs with both centres inside;");
  c.modifiers.add({"bond_installer", "bonds pairs within a gap tolerance, optionally inside a region", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     BondSelection sel;
                     // The contact criterion of the floater count and the specimen report, so that a specimen
                     // without floaters by that count gives every disc its bonds; for gap 0 a tiny tolerance keeps
                     // exactly touching pairs (gap = 0 up to rounding) bonded.
                     sel.gap = analysis::contact_tolerance(p.num("gap"));
                     sel.range = p.num("interaction_range");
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
