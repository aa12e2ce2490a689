// `circle_expansion`: radius expansion inside a circle, for a Brazilian disc whose rim is smooth on a sub-disc
// scale. Random seeds inside a rigid circle of two half-circle arc walls, `top` and `bottom` (the upper and
// lower halves: they meet at the ends of the horizontal diameter, away from the poles the test loads), radii
// grown to a porosity, then every radius scaled by one common factor until the mean stress inside the circle is
// the target, in equilibrium. The rim discs then lie on the circle, where a disc carved from a square lies up
// to a radius inside it. The arcs are the specimen's walls afterwards: the Brazilian test turns them into its
// jaws (`jaws`) or flat platens (`platens`).
//
// The circle stays rigid and the radii move (components/circle_stress.hpp), as in Potyondy & Cundall's genesis,
// rather than a servo moving the walls: walls here only translate, and a circle cannot shrink so.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "components/analysis/rim.hpp"
#include "components/circle_stress.hpp"
#include "components/packers/placement.hpp"
#include "framework/material.hpp"
#include "framework/packer.hpp"
#include "framework/spatial_sort.hpp"

namespace rockdem {

namespace {

struct CircleSpec {
  double diameter, r_min, r_max, porosity, stress, equilibrium, tolerance, gain;
  int64_t count, growth_steps, max_steps;
};

class CircleExpansion final : public Packer {
 public:
  explicit CircleExpansion(CircleSpec s) : s_(s) {}

  double particle_estimate() const override {
    return s_.count > 0 ? double(s_.count) : (1 - s_.porosity) * area() / (std::numbers::pi * mean_r2());
  }
  double scratch_bytes() const override {
    const double cells = std::pow(s_.diameter / (2 * s_.r_min / 3) + 3, 2);
    return cells * double(sizeof(std::vector<uint32_t>)) + particle_estimate() * sizeof(double);
  }

  void pack(Simulation& sim, const BuildContext& ctx, Progress*) override {
    Scene& scene = sim.scene;
    Random rng(ctx.seed);
    const double R = 0.5 * s_.diameter;
    const Vec2 centre(R, R);
    const size_t n = size_t(std::llround(particle_estimate()));
    std::vector<double> final_r(n);
    double solid = 0;
    for (double& r : final_r) {
      r = rng.uniform(s_.r_min, s_.r_max);
      solid += std::numbers::pi * r * r;
    }
    // Scaled so that, grown in full, they fill the circle to the target porosity exactly.
    const double fit = std::sqrt((1 - s_.porosity) * area() / solid);
    for (double& r : final_r) r *= fit;

    // Seeds at a third of their final radius, each a full final radius inside the circle: a seed that grew
    // into the wall would be shot off it.
    const double seed_scale = 1.0 / 3.0;
    std::vector<double> seeds = final_r;
    for (double& r : seeds) r *= seed_scale;
    Particles& p = scene.particles;
    packing::place_random(p, seeds, Vec2(0, 0), Vec2(2 * R, 2 * R), rng, "circle_expansion",
                          [&](const Vec2& x, size_t k) { return (x - centre).norm() + final_r[k] <= R; });
    for (size_t i = 0; i < n; ++i) p.radius[i] = final_r[i];
    // Masses of the final radii from the start: growth changes geometry only, so the time step holds throughout.
    assign_masses(p, ctx.material, ctx.thickness);
    spatial_sort(p);
    final_r = p.radius;
    scene.walls = circle_walls(centre, R);
    // The time step from the candidate pairs at full size, where each seed overlaps the neighbours it will be
    // packed against: taken at the seeds' size, with few contacts, it would be too long for the dense packing.
    sim.prepare();
    sim.begin_phase();
    for (double& r : p.radius) r *= seed_scale;
    sim.log.line("circle_expansion: " + std::to_string(n) + " seeds placed in a circle of diameter " + std::to_string(s_.diameter) +
                 " m; growing radii over " + std::to_string(s_.growth_steps) + " steps");

    const double saved_damping = scene.local_damping;
    scene.local_damping = 0.7;
    for (int64_t k = 1; k <= s_.growth_steps; ++k) {
      set_radii(sim, final_r, seed_scale + (1 - seed_scale) * double(k) / double(s_.growth_steps));
      sim.step({});
    }
    // Installation: the radii scaled together until the packing is at rest at the target stress.
    const CircleStressOutcome installed = hold_circle_stress(sim, Circle{centre, R}, {s_.stress, s_.equilibrium, s_.tolerance, s_.gain, s_.max_steps});
    if (!installed.settled)
      sim.log.warn("circle_expansion: not at rest at the target stress after " + std::to_string(installed.steps) + " steps (max_steps); going on from there");
    scene.local_damping = saved_damping;
    for (Vec2& v : p.vel) v = Vec2::Zero();
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
    assign_masses(p, ctx.material, ctx.thickness);
    sim.prepare();

    double solid_now = 0;
    for (double r : p.radius) solid_now += std::numbers::pi * r * r;
    const analysis::RimProfile rim = analysis::rim_profile(p.pos, p.radius, centre, R);
    std::ostringstream os;
    os << "circle_expansion: packed " << n << " discs in " << installed.rounds << " rounds of " << installed.steps << " steps after growth, porosity "
       << 1 - solid_now / area() << ", mean stress " << installed.stress << " Pa, unbalanced ratio " << installed.unbalanced_ratio << ", radii × "
       << installed.scale << " of the drawn ones; "
       << rim.rim.size() << " rim discs, the deepest " << rim.deepest_gap << " m inside the circle";
    sim.log.line(os.str());
  }

  std::string describe() const override { return "radius expansion in a circle"; }
  std::vector<std::string> wall_names() const override { return {"top", "bottom"}; }
  bool runs_dynamics() const override { return true; }

 private:
  double area() const { return std::numbers::pi * 0.25 * s_.diameter * s_.diameter; }
  double mean_r2() const { return (s_.r_min * s_.r_min + s_.r_min * s_.r_max + s_.r_max * s_.r_max) / 3.0; }

  static std::vector<Wall> circle_walls(const Vec2& centre, double R) {
    std::vector<Wall> walls(2);
    for (int k = 0; k < 2; ++k) {
      const double up = k == 0 ? 1 : -1;
      Wall& w = walls[k];
      w.name = k == 0 ? "top" : "bottom";
      w.a = centre - Vec2(up * R, 0);
      w.b = centre + Vec2(up * R, 0);
      w.inward = Vec2(0, -up);
      w.arc_radius = R;
    }
    return walls;
  }

  static void set_radii(Simulation& sim, const std::vector<double>& base, double factor) {
    Particles& p = sim.scene.particles;
    double grow = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const double r = base[i] * factor;
      grow = std::max(grow, r - p.radius[i]);
      p.radius[i] = r;
    }
    sim.neighbors.note_radius_growth(grow);
  }

  CircleSpec s_;
};

}  // namespace

void register_circle_expansion(Catalog& c) {
  ParamTable t;
  t.number("diameter", units::length, "the circle's diameter: the disc's").above(0);
  t.number("r_min", units::length, "smallest radius (uniform distribution)").above(0);
  t.number("r_max", units::length, "largest radius").above(0);
  t.integer("count", "number of discs (default: from the porosity)").optional().min(1);
  t.number("porosity", units::none, "porosity the grown radii fill the circle to").def(0.16).above(0).below(1);
  t.number("stress", units::stress, "mean stress inside the circle the radii are scaled to hold (the installation stress)").above(0);
  t.number("equilibrium", units::none, "settled when mean unbalanced / mean contact force is below this").def(1e-4).above(0).below(1);
  t.number("servo_tolerance", units::none, "and the mean stress within this fraction of the target").def(0.01).above(0).below(1);
  t.number("gain", units::none, "fraction of the stress error a round of scaling the radii corrects").def(1.0).above(0).max(1);
  t.integer("growth_steps", "steps over which radii grow to full size").def(int64_t(2000)).min(1);
  t.integer("max_steps", "limit on the settling steps after growth").def(int64_t(200000)).min(1);
  c.packers.add({"circle_expansion", "random seeds in a rigid circle, grown to a porosity, radii scaled to an isotropic stress (a Brazilian disc)", t,
                 [](const Params& p, const BuildContext&) -> std::unique_ptr<Packer> {
                   CircleSpec s{p.num("diameter"), p.num("r_min"), p.num("r_max"), p.num("porosity"), p.num("stress"),
                                p.num("equilibrium"), p.num("servo_tolerance"), p.num("gain"),
                                p.has("count") ? p.integer("count") : 0, p.integer("growth_steps"), p.integer("max_steps")};
                   if (s.r_max < s.r_min) p.node("r_max").fail("r_max must not be smaller than r_min");
                   if (4 * s.r_max >= s.diameter) p.node("r_max").fail("discs this large leave no room in the circle (r_max must be below a quarter of the diameter)");
                   return std::make_unique<CircleExpansion>(s);
                 }});
}

}  // namespace rockdem
