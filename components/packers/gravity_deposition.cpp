// `gravity_deposition`: discs placed at random in a tall loose cloud above the box floor and rained onto it
// under gravity, cycled until the heap is at rest; then gravity is taken away, the top wall is brought down
// onto the heap and the four walls install an isotropic stress. The engine has no gravity of its own: here it
// is a body force m·g added after the contact forces each step (packing::BodyForce), used by this packer only.
// A deposit takes long to come to rest (about 1.8 million steps for the 800 discs of the Lac du Bonnet box
// under 2000 m/s^2), hence the large default step limit.
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "components/packers/placement.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/material.hpp"
#include "framework/packer.hpp"
#include "framework/phase.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"
#include "framework/simulation.hpp"
#include "framework/spatial_sort.hpp"
#include "framework/walls.hpp"

namespace rockdem {

namespace {

struct DepositionSpec {
  double width, height, r_min, r_max, porosity, gravity, loose_fill, stress, equilibrium;
  int64_t max_steps;
  bool fire;  // the installation of the stress settles by FIRE
};

class GravityDeposition final : public Packer {
 public:
  explicit GravityDeposition(DepositionSpec s) : s_(s) {}

  void pack(Simulation& sim, const BuildContext& ctx, Progress* progress) override {
    Scene& scene = sim.scene;
    Particles& p = scene.particles;
    Random rng(ctx.seed);
    const size_t n = packing::disc_count(s_.width * s_.height, s_.porosity, s_.r_min, s_.r_max);
    std::vector<double> radii(n);
    double solid = 0;
    for (double& r : radii) {
      r = rng.uniform(s_.r_min, s_.r_max);
      solid += std::numbers::pi * r * r;
    }
    const double cloud = solid / (s_.loose_fill * s_.width);
    scene.walls = make_box(0, s_.width, 0, cloud, 0.2 * std::max(s_.width, cloud));
    packing::place_random(p, radii, Vec2(0, 0), Vec2(s_.width, cloud), rng, "gravity_deposition");
    assign_masses(p, ctx.material, ctx.thickness);
    spatial_sort(p);
    sim.prepare();
    sim.begin_phase();
    const double saved_damping = scene.local_damping;
    scene.local_damping = 0.7;
    packing::BodyForce weight(Vec2(0, -s_.gravity));
    const uint64_t steps = packing::cycle_to_rest(sim, {&weight}, s_.equilibrium, uint64_t(s_.max_steps));
    for (Vec2& v : p.vel) v = Vec2::Zero();
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
    double heap = 0;
    for (size_t i = 0; i < p.size(); ++i) heap = std::max(heap, p.pos[i].y() + p.radius[i]);
    Wall& top = scene.walls[size_t(scene.wall_index("top"))];
    top.a.y() = heap;
    top.b.y() = heap;
    scene.local_damping = saved_damping;
    sim.prepare();
    std::ostringstream os;
    os << "gravity_deposition: " << n << " discs rained under g = " << s_.gravity << " m/s^2 from a cloud " << cloud
       << " m tall, at rest after " << steps << " steps in a heap " << heap << " m tall";
    sim.log.line(os.str());

    packing::install_stress(sim, ctx, progress, s_.stress, s_.equilibrium, uint64_t(s_.max_steps), "gravity_deposition", s_.fire);
  }

  std::string describe() const override { return "gravity deposition"; }
  std::vector<std::string> wall_names() const override { return {"left", "right", "bottom", "top"}; }
  bool runs_dynamics() const override { return true; }

 private:
  DepositionSpec s_;
};

}  // namespace

void register_gravity_deposition(Catalog& c) {
  constexpr units::Dim acceleration{0, 1, -2, 0};
  ParamTable t;
  t.number("width", units::length, "box width").above(0);
  t.number("height", units::length, "height the discs would fill at `porosity` (sets the number of discs)").above(0);
  t.number("r_min", units::length, "smallest radius (uniform distribution)").above(0);
  t.number("r_max", units::length, "largest radius").above(0);
  t.number("porosity", units::none, "porosity that, with the height, sets the number of discs").def(0.18).above(0).below(1);
  t.number("gravity", acceleration, "acceleration the discs fall with (raise it to settle in fewer steps)").def(9.81).above(0);
  t.number("loose_fill", units::none, "solid fraction of the cloud the discs are placed in").def(0.35).above(0).max(0.5);
  t.number("stress", units::stress, "isotropic stress the four walls install once the heap is at rest (gravity off)").above(0);
  t.number("equilibrium", units::none, "at rest when mean unbalanced / mean contact force is below this").def(1e-3).above(0).below(1);
  t.integer("max_steps", "limit on the steps of the deposition and of the installation").def(int64_t(3000000)).min(1);
  packing::add_minimiser_key(t);
  c.packers.add({"gravity_deposition", "discs rained into the box under gravity, settled, then an isotropic stress installed", t,
                 [](const Params& p, const BuildContext&) -> std::unique_ptr<Packer> {
                   DepositionSpec s{p.num("width"), p.num("height"), p.num("r_min"), p.num("r_max"), p.num("porosity"),
                                    p.num("gravity"), p.num("loose_fill"), p.num("stress"), p.num("equilibrium"),
                                    p.integer("max_steps"), packing::minimises_with_fire(p)};
                   if (s.r_max < s.r_min) p.node("r_max").fail("r_max must not be smaller than r_min");
                   if (2 * s.r_max >= std::min(s.width, s.height)) p.node("r_max").fail("discs do not fit in the box");
                   return std::make_unique<GravityDeposition>(s);
                 }});
}

}  // namespace rockdem
