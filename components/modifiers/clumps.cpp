// `clumps`: Cho, Martin & Sego's (2007) way to give a disc specimen grain shape. Every disc is replaced by a
// rigid clump of the same area built from a template (`members` equal discs on a line, overlapping, the
// clump `aspect_ratio` times as long as it is wide), centred where the disc was and turned at random. A clump of
// the disc's area reaches beyond the disc, so the clumps are placed inscribed in their discs first and grown to
// full size over `growth_steps` (as radius expansion grows discs), against servo walls at `stress` or, inside a
// circle of arcs, with the arcs still and then scaled together to that stress; the phase's controllers then
// bring the specimen to rest. Clump before the bond installer.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "components/circle_stress.hpp"
#include "components/packers/placement.hpp"
#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/random.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

struct ClumpSpec {
  int members;
  double aspect_ratio;
  int64_t growth_steps;
  double growth_damping;
};

// The template's members, centres on the x axis about the centroid, equal radii, scaled so that their union
// has the area of a disc of radius 1 (a disc of radius r is then replaced by the template scaled by r).
std::vector<Circle> line_template(int members, double aspect_ratio) {
  std::vector<Circle> t;
  const double spacing = members > 1 ? 2 * (aspect_ratio - 1) / (members - 1) : 0;  // member radius 1
  for (int k = 0; k < members; ++k) t.push_back({Vec2((k - 0.5 * (members - 1)) * spacing, 0), 1.0});
  const double scale = std::sqrt(std::numbers::pi / union_properties(t).area);
  for (Circle& c : t) c.centre *= scale, c.radius *= scale;
  return t;
}

class ClumpGenesis final : public Modifier {
 public:
  ClumpGenesis(ClumpSpec s, double density, uint64_t seed, ConfigNode block, std::unique_ptr<Controller> servo, double stress)
      : s_(s), density_(density), seed_(seed), block_(std::move(block)), servo_(std::move(servo)), stress_(stress) {}

  void apply(Simulation& sim) override {
    Scene& scene = sim.scene;
    Particles& p = scene.particles;
    if (!scene.clumps.empty()) block_.fail("clumps: the specimen is already made of clumps");
    if (sim.contacts->bond_counts().intact > 0 || !sim.events.empty())
      block_.fail("clumps: the specimen is already bonded; put clumps before the bond_installer");
    const std::vector<Circle> shape = line_template(s_.members, s_.aspect_ratio);
    double reach = 0;  // of the unit-area template, about its centroid
    for (const Circle& c : shape) reach = std::max(reach, c.centre.norm() + c.radius);
    const double start = 1.0 / reach;  // inscribed in the disc it replaces

    Random rng(seed_);
    Particles out;
    std::vector<double> full_radius;  // per member, at full size
    std::vector<std::vector<uint32_t>> bodies;
    const size_t n = p.size();
    for (size_t i = 0; i < n; ++i) {
      const double r = p.radius[i], turn = rng.uniform(0, 2 * std::numbers::pi);
      const double cs = std::cos(turn), sn = std::sin(turn);
      std::vector<uint32_t> body;
      for (const Circle& c : shape) {
        const Vec2 d(cs * c.centre.x() - sn * c.centre.y(), sn * c.centre.x() + cs * c.centre.y());
        const uint32_t k = uint32_t(out.size());
        out.add(p.pos[i] + start * r * d, start * r * c.radius);
        out.material[k] = p.material[i];
        out.groups[k] = p.groups[i];
        out.vel[k].setZero();
        full_radius.push_back(r * c.radius);
        // The member's own mass, as a disc of the same density: reports read it; the dynamics use the clump's.
        out.mass[k] = density_ * std::numbers::pi * r * r * c.radius * c.radius * scene.thickness;
        out.inertia[k] = 0.5 * out.mass[k] * r * r * c.radius * c.radius;
        body.push_back(k);
      }
      bodies.push_back(std::move(body));
    }
    p = std::move(out);
    Clumps& cl = scene.clumps;
    for (const auto& body : bodies) add_clump(p, cl, body, density_, scene.thickness);
    // Full-size mass from the start, as radius expansion does: growth changes geometry only.
    for (size_t c = 0; c < cl.size(); ++c) cl.mass[c] /= start * start, cl.inertia[c] /= std::pow(start, 4);
    const std::vector<Vec2> full_offset = [&] {
      std::vector<Vec2> o = cl.offset;
      for (Vec2& v : o) v /= start;
      return o;
    }();
    sim.contacts->load(ContactStateBlock{}, false);
    sim.contacts->load(ContactStateBlock{}, true);
    ++scene.groups_version;
    sim.prepare();
    sim.begin_phase();

    const double saved_damping = scene.local_damping;
    scene.local_damping = s_.growth_damping;
    // The walls hold the stress while the clumps grow (as in radius expansion), or stand still: always inside a
    // circle of arcs, which cannot hold a stress by moving (the clumps are scaled together after, below).
    const std::optional<Circle> circle = closed_circle(scene.walls);
    std::vector<Controller*> controllers;
    if (servo_ && !circle) {
      servo_->begin(scene);
      controllers.push_back(servo_.get());
    } else {
      for (Wall& w : scene.walls) w.velocity.setZero();
    }
    for (int64_t step = 1; step <= s_.growth_steps; ++step) {
      const double scale = start + (1 - start) * double(step) / double(s_.growth_steps);
      double grow = 0;
      for (size_t k = 0; k < cl.members.size(); ++k) {
        const uint32_t i = cl.members[k];
        const double before = cl.offset[k].norm() + p.radius[i];
        cl.offset[k] = full_offset[k] * scale;
        p.radius[i] = full_radius[k] * scale;
        grow = std::max(grow, cl.offset[k].norm() + p.radius[i] - before);
      }
      sim.neighbors.note_radius_growth(grow);
      cl.refresh(p);  // the reach grew
      // Growing clumps meet more neighbours, each a stiffness the step must allow for: the step is made
      // again from the contacts of the moment, never larger than before.
      if (step % 100 == 0 && sim.fixed_dt == 0) scene.dt = std::min(scene.dt, sim.dt_safety * sim.contacts->critical_timestep(scene));
      sim.step(controllers);
    }
    if (servo_ && !circle) servo_->end(scene);
    for (Wall& w : scene.walls) w.velocity.setZero();
    std::ostringstream held;
    if (servo_ && circle) {
      // As circle_expansion installs its stress: every clump scaled by one factor until the mean stress inside
      // the circle is the target at rest; masses follow the area.
      const CircleStressOutcome out = hold_circle_stress(sim, *circle, {stress_, 1e-4, 0.01, 1.0, 1000000});
      for (size_t c = 0; c < cl.size(); ++c) cl.mass[c] *= out.scale * out.scale, cl.inertia[c] *= std::pow(out.scale, 4);
      for (uint32_t i : cl.members) p.mass[i] *= out.scale * out.scale, p.inertia[i] *= std::pow(out.scale, 4);
      held << "; inside the circle, scaled by " << out.scale << " to " << out.stress << " Pa in " << out.rounds << " rounds ("
           << (out.settled ? "at rest" : "not at rest at max_steps") << ")";
    }
    scene.local_damping = saved_damping;
    place_members(p, cl);
    sim.prepare();
    sim.begin_phase();

    const Measures m = measure(sim, StrainReference::of(scene));
    std::ostringstream os;
    os.precision(4);
    os << "clumps: " << cl.size() << " clumps of " << s_.members << " discs (aspect ratio " << s_.aspect_ratio
       << ", each the area of the disc it replaced) grown over " << s_.growth_steps << " steps; largest overlap "
       << m.max_overlap_ratio << " of a radius, unbalanced force ratio " << m.unbalanced_ratio << held.str();
    sim.log.line(os.str());
  }
  std::string describe() const override { return "clumps from a template"; }

 private:
  ClumpSpec s_;
  double density_;
  uint64_t seed_;
  ConfigNode block_;
  std::unique_ptr<Controller> servo_;
  double stress_;
};

}  // namespace

void register_clumps(Catalog& c) {
  ParamTable t;
  t.integer("members", "discs per clump, equal, their centres on a line").def(int64_t(2)).min(1).max(8);
  t.number("aspect_ratio", units::none, "the clump's length over its width (1: a disc; below `members`: members overlap)").def(1.5).min(1);
  t.integer("growth_steps", "steps over which the clumps grow from inscribed in their discs to the discs' area").def(int64_t(20000)).min(1);
  t.number("growth_damping", units::none, "local damping while they grow").def(0.7).min(0).below(1);
  t.number("stress", units::stress, "isotropic stress the walls left, right, bottom and top hold while the clumps grow, or inside a circle of arcs the clumps, scaled together after growing (absent: the walls stand still)").optional().above(0);
  c.modifiers.add({"clumps", "replaces every disc by a rigid clump of the same area from a template, turned at random", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     ClumpSpec s{int(p.integer("members")), p.num("aspect_ratio"), p.integer("growth_steps"), p.num("growth_damping")};
                     if (s.members > 1 && !(s.aspect_ratio < s.members))
                       p.node("aspect_ratio").fail("clumps: with " + std::to_string(s.members) +
                                                   " members the aspect ratio must be below " + std::to_string(s.members) +
                                                   " (at " + std::to_string(s.members) + " they no longer overlap)");
                     if (s.members == 1 && s.aspect_ratio != 1) p.node("aspect_ratio").fail("clumps: one member makes a disc (aspect ratio 1)");
                     if (ctx.material.mass_model != MassModel::disc)
                       p.block().fail("clumps: a clump's mass is its area's (the `disc` mass model); the scenario uses `sphere`");
                     std::unique_ptr<Controller> servo;
                     if (p.has("stress")) servo = packing::isotropic_servo(ctx, p.num("stress"), "clumps");
                     return std::make_unique<ClumpGenesis>(s, ctx.material.density, ctx.seed * 1000003ull + 97, p.block(), std::move(servo),
                                                           p.has("stress") ? p.num("stress") : 0.0);
                   }});
}

}  // namespace rockdem
