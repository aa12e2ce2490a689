#include "framework/simulation.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/integrator.hpp"

namespace rockdem {

void Logger::line(const std::string& text) {
  if (file_.is_open()) file_ << text << '\n' << std::flush;
  if (echo_) std::cerr << text << '\n';
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void Simulation::prepare() {
  Particles& p = scene.particles;
  min_radius_ = 1e300;
  double rsum = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    min_radius_ = std::min(min_radius_, p.radius[i]);
    rsum += p.radius[i];
    p.inv_mass[i] = p.mass[i] > 0 ? 1.0 / p.mass[i] : 0.0;
    p.inv_inertia[i] = p.inertia[i] > 0 ? 1.0 / p.inertia[i] : 0.0;
  }
  double mean_r = p.size() ? rsum / double(p.size()) : 1.0;
  skin_ = skin_setting > 0 ? skin_setting : 0.25 * mean_r;
  scene.box = BoundaryBox::find(scene.walls);
  rotation = contacts->needs_rotation();
  if (!scene.clumps.empty()) {
    place_members(p, scene.clumps);
    scene.clumps.refresh(p);
    // What a law reads of a member's mass (a dashpot's effective mass) is its body's.
    const Clumps& cl = scene.clumps;
    for (size_t c = 0; c < cl.size(); ++c)
      for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) {
        p.inv_mass[cl.members[k]] = 1.0 / cl.mass[c];
        p.inv_inertia[cl.members[k]] = 1.0 / cl.inertia[c];
      }
  }
  force_rebuild_ = true;
}

void Simulation::rebuild() {
  neighbors.build(scene.particles, scene.walls, skin_);
  contacts->sync(neighbors);
  force_rebuild_ = false;
  max_disp2_ = 0;
}

void Simulation::rebuild_with_skin(double skin) {
  neighbors.build(scene.particles, scene.walls, std::max(skin, skin_));
  contacts->sync(neighbors);
  force_rebuild_ = true;  // back to the normal skin at the next step
  max_disp2_ = 0;
}

void Simulation::detect() {
  if (force_rebuild_ || neighbors.due(std::sqrt(max_disp2_), neighbors.wall_displacement(scene.walls), skin_))
    rebuild();
}

void Simulation::begin_phase() {
  rebuild();
  if (fixed_dt > 0) {
    scene.dt = fixed_dt;
  } else {
    scene.dt = dt_safety * contacts->critical_timestep(scene);
  }
  if (!(scene.dt > 0) || !std::isfinite(scene.dt))
    throw SimulationError("could not determine a time step (no particles or no stiffness)");
}

void Simulation::step(const std::vector<Controller*>& controllers) {
  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  detect();
  auto t1 = clock::now();
  stage_times_[0].seconds += std::chrono::duration<double>(t1 - t0).count();

  Particles& p = scene.particles;
  contacts->compute(scene, threads);
  if (auto& ev = contacts->pending_events(); !ev.empty()) {
    for (BondEvent& e : ev) {
      e.step = scene.step + 1;
      e.time = scene.time;
    }
    events.insert(events.end(), ev.begin(), ev.end());
    ev.clear();
  }
  auto t2 = clock::now();
  stage_times_[1].seconds += std::chrono::duration<double>(t2 - t1).count();

  for (Controller* c : controllers) c->apply(scene);
  auto t3 = clock::now();
  stage_times_[2].seconds += std::chrono::duration<double>(t3 - t2).count();

  const Vec2* ref = neighbors.reference_positions().data();
  MotionStats ms;
  if (scene.clumps.empty()) {
    const std::vector<size_t>* ranges = contacts->particle_ranges(threads);
    ms = rotation ? integrate<true>(p, scene.dt, scene.local_damping, ref, threads, ranges)
                  : integrate<false>(p, scene.dt, scene.local_damping, ref, threads, ranges);
  } else {
    // The free discs, then the clumps, which place their members rigidly.
    ms = rotation ? integrate<true, true>(p, scene.dt, scene.local_damping, ref, threads)
                  : integrate<false, true>(p, scene.dt, scene.local_damping, ref, threads);
    const MotionStats mc = integrate_clumps(p, scene.clumps, scene.dt, scene.local_damping, ref, threads);
    ms.max_disp2 = std::max(ms.max_disp2, mc.max_disp2);
    ms.max_step2 = std::max(ms.max_step2, mc.max_step2);
    ms.not_finite += mc.not_finite;
  }
  for (Wall& w : scene.walls) {
    Vec2 d = w.velocity * scene.dt;
    w.a += d;
    w.b += d;
  }
  max_disp2_ = ms.max_disp2;
  scene.time += scene.dt;
  ++scene.step;
  // After the clock: FIRE sets the next step's dt, and this step advanced the time by the dt it integrated with.
  if (fire) fire->adjust(p, scene.clumps, scene.dt, threads);
  stage_times_[3].seconds += seconds_since(t3);

  // A stable explicit step moves no particle by more than a small fraction of its radius; long before the
  // state overflows to NaN, an unstable one does. A particle whose step is already not a number (a NaN force
  // from outside the contact loop, say) is counted apart: the maximum would pass over it.
  const double limit = 0.25 * min_radius_;
  if (ms.not_finite > 0) {
    std::ostringstream os;
    os << "not a number at step " << scene.step << " (t = " << scene.time << " s): " << ms.not_finite
       << " particle(s) moved by a NaN or infinite distance in one step; a force, a velocity or an imposed load is "
          "not finite";
    throw SimulationError(os.str());
  }
  if (!(ms.max_step2 < limit * limit)) {
    std::ostringstream os;
    os << "unstable at step " << scene.step << " (t = " << scene.time << " s): a particle moved "
       << std::sqrt(ms.max_step2) << " m in one step (limit " << limit
       << " m, a quarter of the smallest radius); the time step " << scene.dt
       << " s is too large for the stiffness, or the loading too violent";
    throw SimulationError(os.str());
  }
}

}  // namespace rockdem
