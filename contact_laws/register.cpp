// Every contact law is registered here: adding a law is its header, one line below, its tests/laws/ cases and
// its section of contact_laws/README.md.
#include "contact_laws/contact_bond.hpp"
#include "contact_laws/jiang_bond.hpp"
#include "contact_laws/registration.hpp"
#include "contact_laws/linear.hpp"
#include "contact_laws/parallel_bond.hpp"

namespace rockdem {

void register_contact_laws(Catalog& c) {
  // `linear` picks its rolling-resistance policy at build time, so each variant's loop is compiled for it.
  using Linear = LinearLaw<NoRolling>;
  c.contact_laws.add({"linear", Linear::summary, Linear::table(),
                      [](const Params& pp, const Params& pw, const BuildContext& ctx) -> std::unique_ptr<ContactModel> {
                        const std::string& rolling = pp.str("rolling");
                        if (pw.str("rolling") != rolling)
                          pw.node("rolling").fail("walls must use the same rolling model as particle contacts");
                        if (rolling == "jiang2005") return instantiate<LinearLaw<Jiang2005Rolling>>(pp, pw, ctx);
                        if (rolling == "rrlinear") return instantiate<LinearLaw<RRLinearRolling>>(pp, pw, ctx);
                        return instantiate<Linear>(pp, pw, ctx);
                      },
                      {.has_bonds = Linear::has_bonds, .admissibility = {}}});
  add_law<JiangBondLaw>(c);
  add_law<ParallelBondLaw>(c);
  add_law<ContactBondLaw>(c);
}

}  // namespace rockdem
