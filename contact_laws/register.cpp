#include "contact_laws/linear.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {
// Every law registers the same way: its table, and a factory that instantiates the contact loop for it.
template <class Law>
void add_law(Catalog& c) {
  c.contact_laws.add({Law::name, Law::summary, Law::table(),
                      [](const Params& pp, const Params& pw, const BuildContext& ctx) -> std::unique_ptr<ContactModel> {
                        return std::make_unique<ContactForces<Law>>(Law::parse(pp, ctx.thickness),
                                                                    Law::parse(pw, ctx.thickness));
                      }});
}
}  // namespace

void register_contact_laws(Catalog& c) { add_law<LinearLaw>(c); }

}  // namespace rockdem
