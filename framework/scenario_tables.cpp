// The tables of the scenario's own blocks (validation and `rockdem list` read the same definitions).
#include "framework/scenario.hpp"

namespace rockdem {

ParamTable common_top_table() {
  ParamTable t;
  t.string("name", "scenario name (default: the file name)").optional();
  t.string("description", "free text").optional();
  t.integer("seed", "seed of every random draw; same seed, same result").def(int64_t(1)).min(0);
  t.number("thickness", units::length, "out-of-plane thickness of the 2D specimen").def(1.0).above(0);
  t.string("rockdem_version", "version that wrote a resolved configuration (informational)").optional();
  t.block("material", "particle material").optional();
  t.block("contact_law", "law of particle–particle contacts: name and its parameters");
  t.block("vars", "named values used as $name anywhere in the scenario (vary them with --set vars.name=...)").optional();
  t.string("targets", "lab figures this test is compared with (rockdem compare): beside the scenario, else in the shipped scenario folders or ROCKDEM_PATH").optional();
  t.string("law", "a law parameter set: laws/NAME.yaml (beside the scenario, else in the shipped scenario folders or ROCKDEM_PATH) supplies contact_law (keys set here win)").optional();
  return t;
}

ParamTable scenario_table() {
  ParamTable t = common_top_table();
  t.block_or_list("wall_contact_law", "overrides of the law's parameters for particle–wall contacts: a map for all walls, or a list of {walls: [...], ...}").optional();
  t.block_list("group_contact_law", "parameter blocks for contacts between particles of named groups: [{groups: [...], ...}]").optional();
  t.block("packing_contact_law", "overrides of the law's parameters while the packer runs (e.g. friction: 0 packs densely)").optional();
  t.block("integration", "time step and damping").optional();
  t.block("neighbor", "contact detection").optional();
  t.block("specimen", "how the specimen is made: packer and its parameters");
  t.block_list("recorders", "what is recorded (default: a series every 200 steps; events are added for a bond law)").optional();
  t.block_list("phases", "the sequence of phases");
  t.block("checkpoint", "checkpoints for `rockdem resume`: {every: steps} (0: none)").optional();
  t.string("scenario_folder", "folder the scenario's relative file names refer to (written by resolved configurations)").optional();
  return t;
}

ParamTable checkpoint_table() {
  ParamTable t;
  t.integer("every", "steps between checkpoints (checkpoint.h5 in the run folder; 0: none)").def(int64_t(100000)).min(0);
  return t;
}

ParamTable material_table() {
  ParamTable t;
  t.number("density", units::density, "particle density").def(2650.0).above(0);
  t.choice("mass_model", {"disc", "sphere"}, "disc: cylinder of the thickness; sphere: mass and inertia of a sphere").def("disc");
  return t;
}

ParamTable integration_table() {
  ParamTable t;
  t.number("timestep", units::time, "fixed time step (default: automatic)").optional().above(0);
  t.number("safety", units::none, "automatic step = safety × min √(m/Σk), evaluated at every phase start").def(0.8).above(0).max(1);
  t.number("local_damping", units::none, "Cundall local damping α (0 for dynamics)").def(0.7).min(0).below(1);
  return t;
}

ParamTable neighbor_table() {
  ParamTable t;
  t.number("skin", units::length, "detection margin (default: a quarter of the mean radius)").optional().above(0);
  return t;
}

ParamTable phase_table() {
  ParamTable t;
  t.string("name", "phase name (appears in series.csv and the log)");
  t.block_list("modifiers", "changes made once when the phase starts (e.g. bond_installer)").optional();
  t.block_list("controllers", "boundary controllers active in this phase").optional();
  t.block("stop", "stop condition (first met ends the phase)");
  t.number("local_damping", units::none, "local damping for this phase (0 under FIRE unless given)").optional().min(0).below(1);
  t.choice("minimiser", {"damped", "fire"}, "how a phase that only needs a static state gets there: damped dynamics, or FIRE (framework/fire.hpp; the phase must stop at `equilibrium`, not at a strain or a peak)").def("damped");
  t.string("save_specimen", "save the state at the end of the phase to this file in the run folder").optional();
  t.boolean("zero_velocities", "set particle velocities to zero at the end of the phase").def(false);
  t.choice("escape", {"freeze", "stop", "ignore"}, "discs that leave the walls' box (grown by escape_margin): frozen where they left and counted, a stop with exit 1, or left to fly").def("freeze");
  t.number("escape_margin", units::length, "how far beyond the walls' bounding box a disc has left (default: the box's larger side)").optional().above(0);
  t.block("lua", "a Lua script driving the phase: {script: file, every: N, columns: [...], args: {...}}").optional();
  return t;
}

ParamTable lua_phase_table() {
  ParamTable t;
  t.string("script", "Lua file defining update(run) (and optionally begin(run)), relative to the scenario");
  t.integer("every", "steps between calls of update(run)").def(int64_t(100)).min(1);
  t.string_list("columns", "columns the script records into series.csv with run.record(name, value)").def_list({});
  t.block("args", "values handed to the script as run.args (quantities with units converted to SI)").optional();
  t.integer("instructions", "Lua instructions one call (the script's body, begin, each update) may run before it is stopped as a runaway")
      .def(int64_t(100'000'000)).min(1000);
  return t;
}

}  // namespace rockdem
