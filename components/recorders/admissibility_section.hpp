#pragma once
// The report's statement of whether its parameter set keeps the physical bounds of its bonds
// (contact_laws/README.md §4): `admissible` and the broken bounds in report.json, a paragraph in report.md.
#include <ostream>
#include <vector>

#include "components/analysis/report_keys.hpp"
#include "framework/config.hpp"
#include "framework/json.hpp"

namespace rockdem {

inline void admissibility_section(Json& json, std::ostream& md, const std::vector<Violation>& bounds) {
  json[report_keys::admissible] = bounds.empty();
  if (bounds.empty()) {
    md << "The parameter set is physically admissible (contact_laws/README.md §4).\n\n";
    return;
  }
  Json& list = json[report_keys::inadmissible_bounds] = Json::array();
  md << "**The parameter set is not physically admissible** (run with `admissible: false`):\n\n";
  for (const auto& v : bounds) {
    list.push_back(v.key + ": " + v.bound);
    md << "- `" << v.key << "`: " << v.bound << "\n";
  }
  md << "\n";
}

}  // namespace rockdem
