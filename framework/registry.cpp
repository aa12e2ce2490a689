#include "framework/registry.hpp"

namespace rockdem {

std::vector<Violation> check_admissible(const ContactLawInfo& law, const Params& block, double thickness, const std::string& where) {
  if (!law.admissibility) return {};
  std::vector<Violation> found = law.admissibility(block, thickness);
  if (!found.empty() && block.flag("admissible")) {
    const std::string more = found.size() > 1 ? "; " + std::to_string(found.size() - 1) + " more bound(s) broken" : "";
    block.node(found[0].key).fail("not physically admissible: " + found[0].bound + more +
                                  " (contact_laws/README.md §4; state `admissible: false` in the law block to run it anyway)");
  }
  for (Violation& v : found) v.key = where + "." + v.key;
  return found;
}

const Catalog& Catalog::get() {
  static const Catalog catalog = [] {
    Catalog c;
    register_contact_laws(c);
    register_packers(c);
    register_controllers(c);
    register_recorders(c);
    register_modifiers(c);
    return c;
  }();
  return catalog;
}

}  // namespace rockdem
