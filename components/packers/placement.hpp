#pragma once
// Shared by the packers that build a specimen from a loose cloud (layer by layer, or rained under gravity):
// radii drawn uniformly, random non-overlapping placement in a rectangle, a body force, and a run of steps
// until the assembly is at rest.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "framework/build_context.hpp"
#include "framework/controller.hpp"
#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/particles.hpp"
#include "framework/phase.hpp"
#include "framework/progress.hpp"
#include "framework/random.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"
#include "framework/simulation.hpp"

namespace rockdem::packing {

// Number of discs with radii uniform in [r_min, r_max] whose solid area fills `area` to `porosity`.
inline size_t disc_count(double area, double porosity, double r_min, double r_max) {
  const double mean_r2 = (r_min * r_min + r_min * r_max + r_max * r_max) / 3.0;
  return size_t(std::max(1.0, std::round((1 - porosity) * area / (std::numbers::pi * mean_r2))));
}

// Places discs of the given radii at random centres in [lo, hi] (each wholly inside), not overlapping each
// other nor any disc already in `p`, and where `inside` (when given) accepts disc k's centre. Throws when a
// disc finds no room in 10,000 tries.
inline void place_random(Particles& p, const std::vector<double>& radii, const Vec2& lo, const Vec2& hi, Random& rng,
                         const std::string& who, const std::function<bool(const Vec2&, size_t)>& inside = {}) {
  double rmax = 0;
  for (double r : radii) rmax = std::max(rmax, r);
  for (double r : p.radius) rmax = std::max(rmax, r);
  const double cell = 2 * rmax;
  // The grid spans the rectangle and a cell beyond, where discs placed earlier may reach in.
  const Vec2 g0(lo.x() - cell, lo.y() - cell);
  const size_t nx = size_t((hi.x() - lo.x()) / cell) + 3, ny = size_t((hi.y() - lo.y()) / cell) + 3;
  std::vector<std::vector<uint32_t>> grid(nx * ny);
  auto cell_of = [&](const Vec2& x, size_t& cx, size_t& cy) {
    const double fx = (x.x() - g0.x()) / cell, fy = (x.y() - g0.y()) / cell;
    if (fx < 0 || fy < 0 || fx >= double(nx) || fy >= double(ny)) return false;
    cx = size_t(fx), cy = size_t(fy);
    return true;
  };
  for (uint32_t j = 0; j < p.size(); ++j) {
    size_t cx, cy;
    if (cell_of(p.pos[j], cx, cy)) grid[cy * nx + cx].push_back(j);
  }
  for (size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      const Vec2 x(rng.uniform(lo.x() + r, hi.x() - r), rng.uniform(lo.y() + r, hi.y() - r));
      if (inside && !inside(x, k)) continue;
      // Always inside the grid: the rectangle has a cell of margin on every side.
      size_t cx = 1, cy = 1;
      cell_of(x, cx, cy);
      bool free = true;
      for (size_t yy = cy - 1; yy <= cy + 1 && free; ++yy)
        for (size_t xx = cx - 1; xx <= cx + 1 && free; ++xx)
          for (uint32_t j : grid[yy * nx + xx])
            if ((p.pos[j] - x).norm() < p.radius[j] + r) {
              free = false;
              break;
            }
      if (free) {
        grid[cy * nx + cx].push_back(uint32_t(p.size()));
        p.add(x, r);
        placed = true;
      }
    }
    if (!placed) throw SimulationError(who + ": no room for disc " + std::to_string(k) + " without overlap; make the box taller");
  }
}

// A uniform body force: weight m·g on every free disc, added after the contact forces (a controller runs
// between the forces and the integration).
class BodyForce final : public Controller {
 public:
  explicit BodyForce(Vec2 g) : g_(g) {}
  void begin(Scene&) override {}
  void apply(Scene& scene) override {
    Particles& p = scene.particles;
    for (size_t i = 0; i < p.size(); ++i)
      if (!(p.fixed[i] & (fix_x | fix_y))) p.force[i] += p.mass[i] * g_;
  }
  void end(Scene&) override {}
  std::string describe() const override { return "gravity"; }
  std::string kind() const override { return "gravity"; }

 private:
  Vec2 g_;
};

// Steps with `controllers` until the unbalanced-force ratio is below `equilibrium` (checked every 100 steps),
// at most max_steps (a warning in the log says so); returns the steps taken.
inline uint64_t cycle_to_rest(Simulation& sim, const std::vector<Controller*>& controllers, double equilibrium, uint64_t max_steps) {
  uint64_t n = 0;
  while (n < max_steps) {
    sim.step(controllers);
    ++n;
    if (n % 100 == 0) {
      const Measures m = measure(sim, StrainReference{});
      if (m.unbalanced_ratio > 0 && m.unbalanced_ratio < equilibrium) return n;
    }
  }
  sim.log.warn("not at rest after " + std::to_string(n) + " steps (max_steps); going on from there");
  return n;
}

// Four servo walls holding an isotropic `stress`: the installation of every packer's last phase.
inline std::unique_ptr<Controller> isotropic_servo(const BuildContext& ctx, double stress, const std::string& packer) {
  YAML::Node block;
  block["walls"] = std::vector<std::string>{"left", "right", "bottom", "top"};
  block["stress"] = stress;
  ConfigNode node = ConfigTree::from_yaml(block, packer);
  const auto* e = Catalog::get().controllers.find("servo_wall");
  return e->make(e->table.read(node), ctx);
}

// How a packer's consolidation at its installation stress settles: the `minimiser` key, the same in every packer.
inline void add_minimiser_key(ParamTable& t) {
  t.choice("minimiser", {"damped", "fire"}, "how the packing settles at `stress`: damped dynamics (local damping 0.7) or FIRE (framework/fire.hpp)").def("damped");
}
inline bool minimises_with_fire(const Params& p) { return p.str("minimiser") == "fire"; }

// The packer's last phase: all four walls hold the installation stress until the assembly is at rest; the
// log gives the porosity and the stresses reached.
inline void install_stress(Simulation& sim, const BuildContext& ctx, Progress* progress, double stress, double equilibrium,
                           uint64_t max_steps, const std::string& packer, bool fire = false) {
  Phase consolidate;
  consolidate.name = "pack";
  consolidate.stop.equilibrium = equilibrium;
  consolidate.stop.max_steps = max_steps;
  consolidate.zero_velocities = true;
  consolidate.controllers.push_back(isotropic_servo(ctx, stress, packer));
  if (fire)
    consolidate.fire = true;  // its own dissipation: no local damping
  else
    consolidate.local_damping = 0.7;
  PhaseHooks hooks;
  hooks.progress = progress;
  PhaseOutcome out = run_phase(sim, consolidate, hooks);
  double area_solid = 0;
  for (double r : sim.scene.particles.radius) area_solid += std::numbers::pi * r * r;
  std::ostringstream os;
  os << packer << ": packed " << sim.scene.particles.size() << " discs, porosity " << 1 - area_solid / (out.last.width * out.last.height)
     << " at lateral/axial stress " << out.last.lateral_stress << " / " << out.last.axial_stress << " Pa";
  sim.log.line(os.str());
}

}  // namespace rockdem::packing
