// `radius_expansion`: random non-overlapping seeds in a box, radii grown to a target porosity, then cycled
// against servo walls to equilibrium at an isotropic stress (the PFC recipe for a dense, isotropic packing).
#include <cmath>
#include <numbers>
#include <sstream>

#include "components/packers/placement.hpp"
#include "framework/errors.hpp"
#include "framework/phase.hpp"
#include "framework/random.hpp"
#include "framework/packer.hpp"
#include "framework/registry.hpp"
#include "framework/spatial_sort.hpp"

namespace rockdem {

namespace {

struct ExpansionSpec {
  double width, height, r_min, r_max, porosity, stress, equilibrium;
  int64_t count, growth_steps, max_steps;
  bool fire;  // settle at the stress with FIRE rather than damped dynamics
};

class RadiusExpansion final : public Packer {
 public:
  explicit RadiusExpansion(ExpansionSpec s) : s_(s) {}

  // The same arithmetic as pack(), in floating point, so that an absurd box or radius gives a huge number here
  // rather than a failed allocation there.
  double particle_estimate() const override {
    return s_.count > 0 ? double(s_.count) : (1 - s_.porosity) * s_.width * s_.height / (std::numbers::pi * mean_r2());
  }
  double scratch_bytes() const override {
    const double n = particle_estimate();
    const double fit = std::sqrt((1 - s_.porosity) * s_.width * s_.height / (n * std::numbers::pi * mean_r2()));
    const double cell = 2 * s_.r_max * fit / 3;
    return (s_.width / cell + 1) * (s_.height / cell + 1) * double(sizeof(std::vector<uint32_t>)) + n * sizeof(double);
  }

  void pack(Simulation& sim, const BuildContext& ctx, Progress* progress) override {
    Scene& scene = sim.scene;
    Random rng(ctx.seed);
    const size_t n = size_t(std::llround(particle_estimate()));
    std::vector<double> radii(n);
    double solid = 0;
    for (double& r : radii) {
      r = rng.uniform(s_.r_min, s_.r_max);
      solid += std::numbers::pi * r * r;
    }
    // Scale the drawn radii so that, grown in full, they fill the box to the target porosity exactly.
    const double fit = std::sqrt((1 - s_.porosity) * s_.width * s_.height / solid);
    for (double& r : radii) r *= fit;

    // Seeds at a third of their final radius cover ~1/9 of the solid area, so random placement with
    // rejection converges quickly.
    const double seed_scale = 1.0 / 3.0;
    Particles& p = scene.particles;
    const double rmax = *std::max_element(radii.begin(), radii.end()) * seed_scale;
    const double cell = 2 * rmax;
    const size_t nx = size_t(s_.width / cell) + 1, ny = size_t(s_.height / cell) + 1;
    std::vector<std::vector<uint32_t>> grid(nx * ny);
    for (size_t k = 0; k < n; ++k) {
      const double r = radii[k] * seed_scale;
      bool placed = false;
      for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
        // Kept a full final radius from the walls: a seed that grew into a wall would be shot off it.
        const double margin = radii[k];
        Vec2 x(rng.uniform(margin, s_.width - margin), rng.uniform(margin, s_.height - margin));
        size_t cx = std::min(nx - 1, size_t(x.x() / cell)), cy = std::min(ny - 1, size_t(x.y() / cell));
        bool free = true;
        for (size_t yy = cy > 0 ? cy - 1 : 0; yy <= std::min(ny - 1, cy + 1) && free; ++yy)
          for (size_t xx = cx > 0 ? cx - 1 : 0; xx <= std::min(nx - 1, cx + 1) && free; ++xx)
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
      if (!placed) throw SimulationError("radius_expansion: could not place seed " + std::to_string(k) + " without overlap");
    }
    // Masses of the final radii from the start: growth then changes geometry only, and the time step
    // computed once holds throughout.
    for (size_t i = 0; i < p.size(); ++i) p.radius[i] /= seed_scale;
    assign_masses(p, ctx.material, ctx.thickness);
    spatial_sort(p);
    std::vector<double> final_r = p.radius;
    for (double& r : p.radius) r *= seed_scale;

    scene.walls = make_box(0, s_.width, 0, s_.height, 0.2 * std::max(s_.width, s_.height));
    sim.prepare();
    sim.begin_phase();
    sim.log.line("radius_expansion: " + std::to_string(n) + " seeds placed; growing radii over " +
                 std::to_string(s_.growth_steps) + " steps");
    // The servo walls already act while the radii grow: a packing that cannot reach the porosity without
    // deep overlaps pushes the walls out instead of exploding.
    const double saved_damping = scene.local_damping;
    scene.local_damping = 0.7;
    std::unique_ptr<Controller> growth_servo = packing::isotropic_servo(ctx, s_.stress, "radius_expansion");
    growth_servo->begin(scene);
    for (int64_t k = 1; k <= s_.growth_steps; ++k) {
      const double scale = seed_scale + (1 - seed_scale) * double(k) / double(s_.growth_steps);
      double grow = 0;
      for (size_t i = 0; i < p.size(); ++i) {
        double r = final_r[i] * scale;
        grow = std::max(grow, r - p.radius[i]);
        p.radius[i] = r;
      }
      sim.neighbors.note_radius_growth(grow);
      sim.step({growth_servo.get()});
    }
    growth_servo->end(scene);
    scene.local_damping = saved_damping;
    sim.prepare();  // radii changed: refresh the skin and minimum radius

    // Consolidate: all four walls hold the isotropic stress until the assembly is in equilibrium.
    packing::install_stress(sim, ctx, progress, s_.stress, s_.equilibrium, uint64_t(s_.max_steps), "radius_expansion", s_.fire);
  }

  std::string describe() const override { return "radius expansion"; }
  std::vector<std::string> wall_names() const override { return {"left", "right", "bottom", "top"}; }
  bool runs_dynamics() const override { return true; }

 private:
  double mean_r2() const { return (s_.r_min * s_.r_min + s_.r_min * s_.r_max + s_.r_max * s_.r_max) / 3.0; }
  ExpansionSpec s_;
};

}  // namespace

void register_radius_expansion(Catalog& c) {
  ParamTable t;
  t.number("width", units::length, "box width").above(0);
  t.number("height", units::length, "box height").above(0);
  t.number("r_min", units::length, "smallest radius (uniform distribution)").above(0);
  t.number("r_max", units::length, "largest radius").above(0);
  t.integer("count", "number of discs (default: from the porosity)").optional().min(1);
  t.number("porosity", units::none, "porosity the grown radii fill the box to").def(0.16).above(0).below(1);
  t.number("stress", units::stress, "isotropic stress the servo walls hold while the packing settles").above(0);
  t.number("equilibrium", units::none, "settled when mean unbalanced / mean contact force is below this").def(1e-3).above(0).below(1);
  t.integer("growth_steps", "steps over which radii grow to full size").def(int64_t(2000)).min(1);
  t.integer("max_steps", "limit on the settling steps").def(int64_t(200000)).min(1);
  packing::add_minimiser_key(t);
  c.packers.add({"radius_expansion", "random seeds grown to a porosity, settled at an isotropic stress", t,
                 [](const Params& p, const BuildContext&) -> std::unique_ptr<Packer> {
                   ExpansionSpec s{p.num("width"), p.num("height"), p.num("r_min"), p.num("r_max"),
                                   p.num("porosity"), p.num("stress"), p.num("equilibrium"),
                                   p.has("count") ? p.integer("count") : 0, p.integer("growth_steps"),
                                   p.integer("max_steps"), packing::minimises_with_fire(p)};
                   if (s.r_max < s.r_min) p.node("r_max").fail("r_max must not be smaller than r_min");
                   if (2 * s.r_max >= std::min(s.width, s.height)) p.node("r_max").fail("discs do not fit in the box");
                   return std::make_unique<RadiusExpansion>(s);
                 }});
}

}  // namespace rockdem
