#include "framework/pair_rules.hpp"

#include <algorithm>

namespace rockdem {

std::vector<uint8_t> pair_parameter_sets(const Scene& scene, const PairList& pairs, const std::vector<PairRule>& rules) {
  const Particles& p = scene.particles;
  std::vector<uint8_t> sets(pairs.size(), 0);
  std::vector<std::vector<const Flaw*>> flaws_of(rules.size());
  for (size_t g = 0; g < rules.size(); ++g)
    for (const Flaw& f : scene.flaws)
      if (f.closed && std::find(rules[g].flaws.begin(), rules[g].flaws.end(), f.name) != rules[g].flaws.end())
        flaws_of[g].push_back(&f);
  for (size_t c = 0; c < pairs.size(); ++c) {
    const uint32_t i = pairs.first[c], j = pairs.second[c];
    for (size_t g = 0; g < rules.size(); ++g) {
      const PairRule& r = rules[g];
      // Both discs in the same one of the rule's groups (not each in some group of the list: colour groups
      // cover every disc, so that reading would take in every contact).
      bool applies = (p.groups[i] & p.groups[j] & r.mask) != 0;
      applies = applies || (r.same_grain && p.grain[i] >= 0 && p.grain[i] == p.grain[j]);
      for (const Flaw* f : flaws_of[g]) applies = applies || f->crosses(p.pos[i], p.pos[j]);
      if (applies) sets[c] = uint8_t(g + 1);
    }
  }
  return sets;
}

}  // namespace rockdem
