// `multi_layer_undercompaction`: the Multi-layer with Undercompaction Method (UCM) of Jiang, Konrad &
// Leroueil (2003), in 2D. The specimen is built in `layers` layers of equal disc count. The discs of layer k
// are placed at random in a loose slab above the layers already built, and the top wall is moved down to the
// height H_k, then the assembly is cycled to rest with the wall held there. Each layer is left less dense
// than the final specimen by its undercompaction U_k, so that the layers below, recompacted by those above,
// end at the density of the upper ones.
//
// This project's specification (the paper's own nonlinear criterion could not be read; see scenarios/ldb/README.md, Specimen genesis):
// height-based, as Ladd (1978) defines undercompaction,
//   H_k = (A_1 + … + A_{k−1} + A_k·(1 + U_k)) / ((1 − n)·W),   U_k = U·((N − k)/(N − 1))^p,
// where A_i is the solid area of layer i, n the target porosity, W the width, U the undercompaction of the
// first layer (`undercompaction`) and p the shape of the schedule (`exponent`: 1 is Ladd's linear
// decrease, U_N = 0 always). With one layer U_1 = 0: a single compaction of the whole box to the target.
// After the last layer the four walls hold the installation `stress` (servo) until the assembly is at rest.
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

struct UcmSpec {
  double width, height, r_min, r_max, porosity, undercompaction, exponent, velocity, stress, equilibrium, loose_fill;
  int64_t layers, max_steps;
  bool fire;  // the installation of the stress settles by FIRE
};

class MultiLayerUndercompaction final : public Packer {
 public:
  explicit MultiLayerUndercompaction(UcmSpec s) : s_(s) {}

  void pack(Simulation& sim, const BuildContext& ctx, Progress* progress) override {
    Scene& scene = sim.scene;
    Particles& p = scene.particles;
    Random rng(ctx.seed);
    const size_t n = packing::disc_count(s_.width * s_.height, s_.porosity, s_.r_min, s_.r_max);
    const size_t nl = size_t(s_.layers);
    if (n < nl) throw ConfigError("multi_layer_undercompaction: fewer discs than layers");
    std::vector<std::vector<double>> radii(nl);
    std::vector<double> solid(nl, 0);
    for (size_t k = 0; k < n; ++k) {
      const size_t layer = k * nl / n;
      radii[layer].push_back(rng.uniform(s_.r_min, s_.r_max));
      solid[layer] += std::numbers::pi * radii[layer].back() * radii[layer].back();
    }
    // Loose slab of each layer: its discs fill it to `loose_fill`, far below random jamming, so that random
    // placement finds room.
    std::vector<double> slab(nl);
    double tallest = 0, below = 0;
    for (size_t k = 0; k < nl; ++k) {
      slab[k] = solid[k] / (s_.loose_fill * s_.width);
      tallest = std::max(tallest, below + slab[k]);
      below += solid[k] / ((1 - s_.porosity) * s_.width);
    }
    scene.walls = make_box(0, s_.width, 0, tallest, 0.2 * std::max(s_.width, tallest));
    const int top = scene.wall_index("top");
    const double saved_damping = scene.local_damping;
    std::ostringstream os;
    os << "multi_layer_undercompaction: " << n << " discs in " << nl << " layers, undercompaction " << s_.undercompaction
       << ", exponent " << s_.exponent;
    sim.log.line(os.str());

    double built_solid = 0, floor = 0;
    for (size_t k = 0; k < nl; ++k) {
      const double u = nl > 1 ? s_.undercompaction * std::pow(double(nl - 1 - k) / double(nl - 1), s_.exponent) : 0.0;
      const double target = (built_solid + solid[k] * (1 + u)) / ((1 - s_.porosity) * s_.width);
      // The wall goes up to the slab's top (above every disc: no contact is made by the jump), the new discs
      // are placed in the slab, and the wall comes down to the layer's height.
      const double slab_top = floor + slab[k];
      set_wall_y(scene.walls[size_t(top)], slab_top);
      place_random(p, radii[k], Vec2(0, floor), Vec2(s_.width, slab_top), rng);
      for (size_t i = p.size() - radii[k].size(); i < p.size(); ++i) assign_mass(p, i, ctx.material, ctx.thickness);
      sim.prepare();
      sim.begin_phase();
      scene.local_damping = 0.7;
      Wall& w = scene.walls[size_t(top)];
      uint64_t steps = 0;
      // Moved, not servo-controlled: the layer's height is the criterion, whatever the stress it takes.
      // No step limit: the wall is moved kinematically, so it reaches the height in distance / (v·dt) steps.
      while (w.a.y() > target) {
        w.velocity = Vec2(0, -std::min(s_.velocity, (w.a.y() - target) / scene.dt));
        sim.step({});
        ++steps;
      }
      w.velocity = Vec2::Zero();
      steps += packing::cycle_to_rest(sim, {}, s_.equilibrium, uint64_t(s_.max_steps));
      for (Vec2& v : p.vel) v = Vec2::Zero();
      std::fill(p.omega.begin(), p.omega.end(), 0.0);
      built_solid += solid[k];
      floor = target;
      double layer_porosity = 1 - built_solid / (s_.width * target);
      std::ostringstream ls;
      ls << "multi_layer_undercompaction: layer " << k + 1 << " of " << nl << ": U = " << u << ", top wall at " << target
         << " m, porosity of the layers so far " << layer_porosity << ", " << steps << " steps";
      sim.log.line(ls.str());
    }
    scene.local_damping = saved_damping;
    spatial_sort(p);
    sim.prepare();

    // The installation stress, held by all four walls until the assembly is at rest.
    packing::install_stress(sim, ctx, progress, s_.stress, s_.equilibrium, uint64_t(s_.max_steps), "multi_layer_undercompaction", s_.fire);
  }

  std::string describe() const override { return "multi-layer undercompaction"; }
  std::vector<std::string> wall_names() const override { return {"left", "right", "bottom", "top"}; }
  bool runs_dynamics() const override { return true; }

 private:
  static void set_wall_y(Wall& w, double y) {
    w.a.y() = y;
    w.b.y() = y;
  }
  static void place_random(Particles& p, const std::vector<double>& r, const Vec2& lo, const Vec2& hi, Random& rng) {
    packing::place_random(p, r, lo, hi, rng, "multi_layer_undercompaction");
  }
  UcmSpec s_;
};

}  // namespace

void register_multi_layer_undercompaction(Catalog& c) {
  ParamTable t;
  t.number("width", units::length, "box width").above(0);
  t.number("height", units::length, "specimen height the layers are compacted to").above(0);
  t.number("r_min", units::length, "smallest radius (uniform distribution)").above(0);
  t.number("r_max", units::length, "largest radius").above(0);
  t.number("porosity", units::none, "target porosity of the whole specimen (sets the number of discs)").def(0.18).above(0).below(1);
  t.integer("layers", "number of layers N").def(int64_t(5)).min(1).max(100);
  t.number("undercompaction", units::none, "undercompaction U of the first layer (U_k = U·((N−k)/(N−1))^p)").def(0.1).min(0).below(1);
  t.number("exponent", units::none, "shape p of the undercompaction schedule (1: linear, as Ladd 1978)").def(1.0).above(0);
  t.number("velocity", units::velocity, "speed of the top wall while it compacts a layer").def(2.0).above(0);
  t.number("loose_fill", units::none, "solid fraction of the loose slab a layer's discs are placed in").def(0.35).above(0).max(0.5);
  t.number("stress", units::stress, "isotropic stress the four walls install once every layer is built").above(0);
  t.number("equilibrium", units::none, "at rest when mean unbalanced / mean contact force is below this").def(1e-3).above(0).below(1);
  t.integer("max_steps", "limit on the steps of each rest after a compaction, and of the installation").def(int64_t(200000)).min(1);
  packing::add_minimiser_key(t);
  c.packers.add({"multi_layer_undercompaction", "layers placed loose and compacted one by one, each undercompacted (UCM, Jiang et al. 2003)", t,
                 [](const Params& p, const BuildContext&) -> std::unique_ptr<Packer> {
                   UcmSpec s{p.num("width"), p.num("height"), p.num("r_min"), p.num("r_max"), p.num("porosity"),
                             p.num("undercompaction"), p.num("exponent"), p.num("velocity"), p.num("stress"),
                             p.num("equilibrium"), p.num("loose_fill"), p.integer("layers"), p.integer("max_steps"),
                             packing::minimises_with_fire(p)};
                   if (s.r_max < s.r_min) p.node("r_max").fail("r_max must not be smaller than r_min");
                   if (2 * s.r_max >= std::min(s.width, s.height / double(s.layers)))
                     p.node("r_max").fail("discs do not fit in a layer (height / layers)");
                   return std::make_unique<MultiLayerUndercompaction>(s);
                 }});
}

}  // namespace rockdem
