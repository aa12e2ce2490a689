#include "contact_laws/contact_bond.hpp"
#include "contact_laws/jiang_bond.hpp"
#include "contact_laws/linear.hpp"
#include "contact_laws/parallel_bond.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

template <class Law>
std::unique_ptr<ContactModel> instantiate(const Params& pp, const Params& pw, const BuildContext& ctx) {
  return std::make_unique<ContactForces<Law>>(Law::parse(pp, ctx.thickness), Law::parse(pw, ctx.thickness));
}

// Every law registers the same way: its table, and a factory that instantiates the contact loop for it.
template <class Law>
void add_law(Catalog& c) {
  c.contact_laws.add({Law::name(), Law::summary, Law::table(), instantiate<Law>});
}

}  // namespace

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
                      }});
  add_law<JiangBondLaw>(c);
  add_law<ParallelBondLaw>(c);
  add_law<ContactBondLaw>(c);
}

}  // namespace rockdem
