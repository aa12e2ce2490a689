#pragma once
// Which parameter set each particle–particle contact takes when a scenario gives some contacts their own: a
// group's (both particles in it), a grain block's (both in one Voronoi grain), a closed flaw's (the line between
// the centres crosses it). Law-independent, so it lives apart from the contact loop compiled for each law.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/neighbor.hpp"
#include "framework/scene.hpp"

namespace rockdem {

struct PairRule {
  uint64_t mask;                   // both particles in the same one of these groups, or
  std::vector<std::string> flaws;  // the pair lies across one of these closed flaws, or
  bool same_grain = false;         // both particles in one Voronoi grain
};

// Per pair: 0 for the law's own parameters, k for the k-th rule's (the last rule that applies wins).
std::vector<uint8_t> pair_parameter_sets(const Scene& scene, const PairList& pairs, const std::vector<PairRule>& rules);

}  // namespace rockdem
