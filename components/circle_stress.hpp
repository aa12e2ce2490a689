#pragma once
// A mean stress held inside a rigid circle of arc walls by scaling every radius by one factor, as in Potyondy &
// Cundall's (2004) genesis: walls here only translate, and a circle cannot shrink by translating its arcs.
// circle_expansion installs its stress so; floaters restores it so after each round.
#include <cstdint>
#include <optional>
#include <vector>

#include "framework/simulation.hpp"

namespace rockdem {

// The circle the walls close: every wall an arc, all of one circle, spanning it whole (circle_expansion's two
// halves). None otherwise.
std::optional<Circle> closed_circle(const std::vector<Wall>& walls);

// The mean stress inside the circle, compression positive: the trace of the contacts' Σ branch ⊗ force over
// twice the circle's volume (the voids carry none).
double circle_mean_stress(const Simulation& sim, const Circle& c);

struct CircleStressSpec {
  double stress = 0, equilibrium = 1e-4, tolerance = 0.01, gain = 1;
  int64_t max_steps = 200000;
};
struct CircleStressOutcome {
  double scale = 1, stress = 0, unbalanced_ratio = 1;
  int64_t rounds = 0, steps = 0;
  bool settled = false;
};

// Rounds of: every radius scaled by the factor that brings the mean stress to the target with the discs where
// they are, then cycling toward rest; until at rest within the tolerance of the target, or max_steps. A
// packing that overfills the circle is relieved in the first round; contacts that open make the next rounds
// finer. Masses are the caller's to follow.
CircleStressOutcome hold_circle_stress(Simulation& sim, const Circle& c, const CircleStressSpec& spec);

}  // namespace rockdem
