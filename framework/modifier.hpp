#pragma once
// Modifiers change the specimen once, at the start of a phase (after its fresh neighbour list): install
// bonds, cut flaws, assign groups.
#include <string>
#include <vector>

#include "framework/simulation.hpp"

namespace rockdem {

class Modifier {
 public:
  virtual ~Modifier() = default;
  virtual void apply(Simulation& sim) = 0;
  virtual std::string describe() const = 0;
  // Walls this modifier takes away, so the walls a scenario ends with are known before it runs.
  virtual std::vector<std::string> removed_walls() const { return {}; }
};

}  // namespace rockdem
