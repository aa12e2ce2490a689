#pragma once
// Phases: the scenario's sequence (pack, consolidate, load, …). Each has its own controllers and stop
// condition; recorders are shared by the run. A phase ends when the first of its conditions is met.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/config.hpp"
#include "framework/controller.hpp"
#include "framework/escape.hpp"
#include "framework/modifier.hpp"
#include "framework/progress.hpp"
#include "framework/recorder.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

struct StopRule {
  std::optional<uint64_t> steps;
  std::optional<double> time;            // s of phase time
  std::optional<double> axial_strain;    // compression positive
  std::optional<double> peak_drop;       // stop once the deviator fell this fraction below its peak
  std::optional<double> equilibrium;     // mean unbalanced force / mean contact force below this
  double servo_tolerance = 0.01;         // with equilibrium: servo stresses within this relative error
  uint64_t max_steps = 10'000'000;       // a limit, not a goal: reaching it is reported as such
  uint64_t check_every = 100;

  static ParamTable table();
  static StopRule parse(const ConfigNode& node, bool scripted = false);
};

// A script that drives a phase (Lua): it reads what the run measures and sets what the controllers do.
class PhaseScript {
 public:
  virtual ~PhaseScript() = default;
  virtual uint64_t every() const = 0;
  virtual void begin(Simulation& sim, std::vector<Controller*>& controllers, const Measures& m) = 0;
  // Returns true when the script marked the phase finished.
  virtual bool update(Simulation& sim, std::vector<Controller*>& controllers, const Measures& m, double peak) = 0;
};

struct Phase {
  std::string name;
  std::unique_ptr<PhaseScript> script;  // optional
  std::vector<std::unique_ptr<Modifier>> modifiers;  // applied once, when the phase starts
  std::vector<std::unique_ptr<Controller>> controllers;
  StopRule stop;
  std::optional<double> local_damping;  // overrides the run's setting for this phase
  bool fire = false;                    // minimise with FIRE (no local damping unless the phase sets it)
  std::string save_specimen;            // file name in the run folder, or empty
  bool zero_velocities = false;         // at the end: particles at rest (packers use it)
  EscapeRule escape;                    // what happens to discs that leave the box
};

struct PhaseOutcome {
  uint64_t steps = 0;
  std::string reason;
  bool reached_limit = false;  // ended at max_steps without its goal
  Measures last;
};

// Where a phase stands: what a checkpoint stores so that a resumed phase continues exactly.
struct PhaseProgress {
  uint64_t start_step = 0;
  double start_time = 0;
  StrainReference ref;
  double peak = -1e300;
  std::vector<std::vector<double>> controller_state;  // Controller::state() of each of the phase's controllers
  std::vector<double> fire_state;                     // Fire::state() in a FIRE phase
};

struct PhaseHooks {
  std::vector<Recorder*> recorders;
  Progress* progress = nullptr;
  std::function<void(const Phase&)> after;  // e.g. save the specimen
  uint64_t checkpoint_every = 0;            // steps; 0: no checkpoints
  std::function<void(const Phase&, const PhaseProgress&)> checkpoint;
};

// Runs a phase from its start, or — given `resume` — continues it from a checkpoint: modifiers and the
// time step are not redone, controllers take up their saved state.
PhaseOutcome run_phase(Simulation& sim, Phase& phase, const PhaseHooks& hooks, const PhaseProgress* resume = nullptr);

}  // namespace rockdem
