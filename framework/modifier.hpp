#pragma once
// Modifiers change the specimen once, at the start of a phase (after its fresh neighbour list): install
// bonds, cut flaws, assign groups.
#include <string>

#include "framework/simulation.hpp"

namespace rockdem {

class Modifier {
 public:
  virtual ~Modifier() = default;
  virtual void apply(Simulation& sim) = 0;
  virtual std::string describe() const = 0;
};

}  // namespace rockdem
