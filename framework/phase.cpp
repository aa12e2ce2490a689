#include "framework/phase.hpp"

#include "framework/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace rockdem {

ParamTable StopRule::table() {
  ParamTable t;
  t.integer("steps", "stop after this many steps of the phase").optional().min(1);
  t.number("time", units::time, "stop after this much simulated time").optional().above(0);
  t.number("axial_strain", units::none, "stop when the axial strain (compression positive) reaches this").optional();
  t.number("peak_drop", units::none, "stop when the load (deviatoric stress; tensile stress under grips) fell this fraction below its peak").optional().above(0).below(1);
  t.number("equilibrium", units::none, "stop when mean unbalanced / mean contact force is below this").optional().above(0).below(1);
  t.number("servo_tolerance", units::none, "with equilibrium: servo walls within this relative stress error").def(0.01).above(0);
  t.integer("max_steps", "hard limit on the phase's steps").def(int64_t(10'000'000)).min(1);
  t.integer("check_every", "steps between evaluations of the stop conditions").def(int64_t(100)).min(1);
  return t;
}

StopRule StopRule::parse(const ConfigNode& node, bool scripted) {
  Params p = table().read(node);
  StopRule r;
  if (p.has("steps")) r.steps = uint64_t(p.integer("steps"));
  if (p.has("time")) r.time = p.num("time");
  if (p.has("axial_strain")) r.axial_strain = p.num("axial_strain");
  if (p.has("peak_drop")) r.peak_drop = p.num("peak_drop");
  if (p.has("equilibrium")) r.equilibrium = p.num("equilibrium");
  r.servo_tolerance = p.num("servo_tolerance");
  r.max_steps = uint64_t(p.integer("max_steps"));
  r.check_every = uint64_t(p.integer("check_every"));
  if (!scripted && !r.steps && !r.time && !r.axial_strain && !r.peak_drop && !r.equilibrium)
    node.fail("a phase needs a stop condition: one of steps, time, axial_strain, peak_drop, equilibrium (or a script that calls run.finish())");
  return r;
}

namespace {

// A phase that can end only by straining the specimen, when nothing strains it fast enough, would run to
// max_steps (ten million by default) and end with nothing: found now, from the strain rate its controllers
// impose and the time step, and said with the numbers that explain it.
void check_reachable(const Phase& phase, const std::vector<Controller*>& controllers, const Scene& scene) {
  const StopRule& stop = phase.stop;
  if (!(stop.axial_strain || stop.peak_drop) || stop.steps || stop.time || stop.equilibrium) return;
  double rate = 0;
  for (const Controller* c : controllers) {
    const std::optional<double> r = c->axial_strain_rate(scene);
    if (!r) return;  // a servo or a membrane: its motion follows the specimen, not a schedule
    rate += *r;
  }
  std::ostringstream os;
  os << "phase " << phase.name << ": ";
  if (!(rate > 0)) {
    os << "its stop needs the specimen strained (axial_strain or peak_drop), and no controller strains it: give a "
          "platen or a grip with a speed, or a steps, time or equilibrium stop";
    throw SimulationError(os.str());
  }
  if (!stop.axial_strain) return;
  const double steps = std::abs(*stop.axial_strain) / (rate * scene.dt);
  if (steps > double(stop.max_steps)) {
    os << "reaching an axial strain of " << *stop.axial_strain << " at " << rate << " 1/s with a time step of " << scene.dt
       << " s takes " << steps << " steps, more than max_steps " << stop.max_steps
       << ": the time step is far too small for the loading (check the stiffness and the density, which set it: "
          "dt ~ sqrt(m/k)), or the loading far too slow";
    throw SimulationError(os.str());
  }
}

}  // namespace

PhaseOutcome run_phase(Simulation& sim, Phase& phase, const PhaseHooks& hooks, const PhaseProgress* resume) {
  Scene& scene = sim.scene;
  std::vector<Controller*> controllers;
  for (auto& c : phase.controllers) controllers.push_back(c.get());
  const double saved_damping = scene.local_damping;
  if (phase.fire) scene.local_damping = 0;  // FIRE is the dissipation: its velocity resets and turns
  if (phase.local_damping) scene.local_damping = *phase.local_damping;

  if (resume && phase.script)
    throw ConfigError("phase " + phase.name + ": a phase driven by a Lua script cannot be resumed from a checkpoint "
                      "(the script's state is not saved); rerun the scenario");
  if (!resume) {
    sim.begin_phase();
    for (auto& mod : phase.modifiers) mod->apply(sim);
    for (Controller* c : controllers) c->begin(scene);
    if (phase.fire) sim.fire.emplace(scene.dt);
  } else {
    sim.invalidate_neighbors();  // the saved time step stays; only the candidate lists are rebuilt
    for (size_t k = 0; k < controllers.size(); ++k)
      controllers[k]->resume(scene, k < resume->controller_state.size() ? resume->controller_state[k] : std::vector<double>{});
    if (phase.fire) {
      sim.fire.emplace(scene.dt);
      sim.fire->resume(resume->fire_state);
    }
  }
  const StrainReference ref = resume ? resume->ref : StrainReference::of(scene);
  const uint64_t start_step = resume ? resume->start_step : scene.step;
  const double start_time = resume ? resume->start_time : scene.time;
  {
    std::ostringstream os;
    os << "phase " << phase.name << ": dt = " << scene.dt << " s, local damping " << scene.local_damping;
    if (phase.fire) os << ", minimised by FIRE";
    for (Controller* c : controllers) os << "; " << c->describe();
    sim.log.line(os.str());
  }
  if (hooks.progress) hooks.progress->begin_phase(phase.name);
  if (phase.script) phase.script->begin(sim, controllers, measure(sim, ref, controllers));

  const StopRule& stop = phase.stop;
  const bool needs_measures = stop.axial_strain || stop.peak_drop || stop.equilibrium;
  if (!resume && !phase.script) check_reachable(phase, controllers, scene);
  double peak = resume ? resume->peak : -1e300;
  double measured_fraction = -1, first_ratio = -1;  // progress estimates from the last check
  PhaseOutcome out;
  // The interior stress costs a pass over the contacts: only for a recorder that reads it, at its record steps.
  const auto& recorders = hooks.recorders;
  const bool any_stress = std::any_of(recorders.begin(), recorders.end(), [&](const Recorder* r) { return r->needs_interior_stress(phase.name); });
  auto interior = [&](Measures& into, bool stress) { stress ? measure_interior(sim, ref, into) : measure_interior(scene, ref, into); };
  Measures m = measure(sim, ref, controllers);
  interior(m, any_stress);
  if (!resume)
    for (Recorder* r : hooks.recorders) r->record(sim, phase.name, m);

  while (true) {
    sim.step(controllers);
    const uint64_t n = scene.step - start_step;
    bool record_now = false, stress_now = false;
    for (Recorder* r : hooks.recorders) {
      const bool due = n % r->interval() == 0;
      record_now = record_now || due;
      stress_now = stress_now || (due && r->needs_interior_stress(phase.name));
    }
    const bool check_now = n % stop.check_every == 0;
    const bool script_now = phase.script && n % phase.script->every() == 0;
    const auto t_script = script_now ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    if (record_now || script_now || (check_now && needs_measures)) m = measure(sim, ref, controllers);
    if (record_now) interior(m, stress_now);  // only where a recorder reads it
    bool script_done = false;
    if (script_now) {
      peak = std::max(peak, m.load);
      script_done = phase.script->update(sim, controllers, m, peak);
      // What scripting costs: its call and the measurements it needed (unless a recorder needed them too).
      sim.script_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t_script).count();
    }
    if (record_now)
      for (Recorder* r : hooks.recorders)
        if (n % r->interval() == 0) r->record(sim, phase.name, m);

    double fraction = measured_fraction;
    if (stop.steps) fraction = std::max(fraction, double(n) / double(*stop.steps));
    if (stop.time) fraction = std::max(fraction, (scene.time - start_time) / *stop.time);

    std::string reason;
    if (script_done) reason = "finished by the script";
    if (stop.steps && n >= *stop.steps) reason = "steps reached";
    if (stop.time && scene.time - start_time >= *stop.time) reason = "time reached";
    if (check_now && needs_measures) {
      measured_fraction = -1;
      if (stop.axial_strain) {
        // A negative limit is an extension (direct tension): reached from above.
        measured_fraction = std::max(measured_fraction, m.axial_strain / *stop.axial_strain);
        if (*stop.axial_strain >= 0 ? m.axial_strain >= *stop.axial_strain : m.axial_strain <= *stop.axial_strain)
          reason = "axial strain reached";
      }
      if (stop.peak_drop) {
        peak = std::max(peak, m.load);
        if (peak > 0 && m.load <= (1 - *stop.peak_drop) * peak) reason = "load fell below its peak";
      }
      if (stop.equilibrium && m.unbalanced_ratio > 0) {
        // Progress toward equilibrium on a log scale: the ratio falls roughly exponentially.
        if (first_ratio < 0) first_ratio = std::max(m.unbalanced_ratio, 10 * *stop.equilibrium);
        measured_fraction = std::max(measured_fraction, std::log(first_ratio / m.unbalanced_ratio) /
                                                            std::log(first_ratio / *stop.equilibrium));
      }
      fraction = std::max(fraction, measured_fraction);
      if (stop.equilibrium && m.unbalanced_ratio < *stop.equilibrium) {
        double err = 0;
        for (Controller* c : controllers) err = std::max(err, c->relative_error(scene));
        if (err <= stop.servo_tolerance) reason = "equilibrium";
      }
    }
    if (reason.empty() && n >= stop.max_steps) {
      reason = "max_steps reached before the stop condition";
      out.reached_limit = true;
    }
    if ((n & 255) == 0 || !reason.empty()) handle_escapes(sim, phase.escape, phase.name);
    if (hooks.progress && (n & 255) == 0) {
      // A drop after the peak ends the phase sooner than any other stop foresees: the time left is then at
      // most what they give, and past the peak the line says how far the drop has gone.
      std::string note;
      if (stop.peak_drop && peak > 0 && m.load < peak) {
        const int dropped = int(100 * (1 - m.load / peak)), ends = int(std::lround(100 * *stop.peak_drop));
        if (dropped > 0) note = "load " + std::to_string(dropped) + " % below its peak (ends at " + std::to_string(ends) + " %)";
      }
      hooks.progress->update(n, std::clamp(fraction, -1.0, 1.0), stop.peak_drop.has_value(), note);
    }
    if (hooks.checkpoint && hooks.checkpoint_every && n % hooks.checkpoint_every == 0 && reason.empty()) {
      PhaseProgress pr{start_step, start_time, ref, peak, {}};
      for (Controller* c : controllers) pr.controller_state.push_back(c->state());
      if (sim.fire) pr.fire_state = sim.fire->state();
      hooks.checkpoint(phase, pr);
    }
    if (!reason.empty()) {
      out.steps = n;
      out.reason = reason;
      break;
    }
  }
  for (Controller* c : controllers) c->end(scene);
  if (sim.fire) {
    std::ostringstream os;
    os << "phase " << phase.name << ": FIRE went uphill (every body stopped) in " << sim.fire->uphill_steps() << " of "
       << sim.fire->uphill_steps() + sim.fire->downhill_steps() << " steps";
    sim.log.line(os.str());
    scene.dt = sim.fire->max_dt();  // what the phase would have ended with
    sim.fire.reset();
  }
  if (phase.zero_velocities) {
    auto& p = scene.particles;
    std::fill(p.vel.begin(), p.vel.end(), Vec2::Zero());
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
  }
  out.last = measure(sim, ref, controllers);
  interior(out.last, any_stress);
  // Each recorder also gets the phase's last state, unless it was just recorded.
  for (Recorder* r : hooks.recorders)
      if (out.steps % r->interval() != 0) r->record(sim, phase.name, out.last);
  if (hooks.progress) hooks.progress->end_phase(out.steps, out.reason);
  {
    std::ostringstream os;
    os << "phase " << phase.name << ": ended after " << out.steps << " steps (" << out.reason
       << "), t = " << scene.time << " s, unbalanced ratio " << out.last.unbalanced_ratio;
    if (const size_t gone = count_escaped(sim, phase.escape)) os << ", " << gone << " discs frozen outside the box";
    if (out.last.box)
      os << ", axial strain " << out.last.axial_strain << ", stresses (axial, lateral) " << out.last.axial_stress
         << ", " << out.last.lateral_stress << " Pa";
    sim.log.line(os.str());
    for (Controller* c : controllers)
      if (std::string note = c->end_note(); !note.empty()) sim.log.line("phase " + phase.name + ": " + note);
    if (out.reached_limit) sim.log.warn("phase " + phase.name + " hit max_steps before its stop condition");
    // Linear contacts are a small-overlap model: past a tenth of a radius the discs' shapes, not the springs,
    // would govern real grains, and the packing's geometry (porosity, branch vectors) is off.
    if (out.last.max_overlap_ratio > 0.1)
      sim.log.warn("phase " + phase.name + ": contact overlaps reach " + std::to_string(int(std::lround(100 * out.last.max_overlap_ratio))) +
                   " % of a radius (above 10 %): the contact stiffness is low for this stress; raise it or lower the stress");
  }
  if (hooks.after) hooks.after(phase);
  scene.local_damping = saved_damping;
  return out;
}

}  // namespace rockdem
