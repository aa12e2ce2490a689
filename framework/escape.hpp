#pragma once
// Discs that leave the box: fragments of an impact, the debris of a bond avalanche, or the first sign of an
// unstable step. Left alone they fly on, stretch the neighbour grid and dominate the kinetic energy; so a phase
// either freezes them where they left (counted, and out of the dynamics: nothing is near them), or stops with
// a diagnosis. The box is the walls' bounding box, grown on every side by a margin; a scene without walls has
// no box.
#include <cstddef>
#include <optional>
#include <string>

#include "framework/simulation.hpp"

namespace rockdem {

class Params;

struct EscapeRule {
  enum class Action { freeze, stop, ignore };
  Action action = Action::freeze;
  std::optional<double> margin;  // default: the box's larger side

  static EscapeRule parse(const Params& phase);
};

// Looks for discs outside the box that are not frozen yet; freezes them (and logs how many) or throws a
// SimulationError naming the phase, the step, the count and the fastest. Returns the number newly frozen.
size_t handle_escapes(Simulation& sim, const EscapeRule& rule, const std::string& phase);

// Discs outside the box now (the frozen escapers): for the phase's last log line.
size_t count_escaped(const Simulation& sim, const EscapeRule& rule);

}  // namespace rockdem
