// Sign conventions and the rotating contact frame, in one place: a bonded pair is sheared, then turned
// rigidly through 90°. Shear force and moment are kept as scalars in the contact frame, so they must come
// out unchanged while the force vectors on the particles turn with the pair.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include "support.hpp"

using namespace rockdem;

namespace {

// Imposes velocities that carry both discs from their positions to the next ones of a prescribed motion.
class Motion final : public Controller {
 public:
  std::function<void(Scene&)> set;
  void begin(Scene&) override {}
  void end(Scene&) override {}
  void apply(Scene& s) override { set(s); }
  std::string describe() const override { return "test motion"; }
  std::string kind() const override { return "test"; }
};

}  // namespace

TEST_CASE("contact frame: shear force and moment turn with a rigidly rotating pair; signs", "[frame]") {
  Simulation sim;
  sim.contacts = test::make_law("jiang_bond", "{kn: 1.0e7, ks: 4.0e6, tensile_strength: 1e12 Pa, compressive_strength: 1e13 Pa, shear_strength: 1e12 Pa}", 0.01);
  sim.scene.thickness = 0.01;
  Particles& p = sim.scene.particles;
  const double r = 1e-3;
  p.add(Vec2(0, 0), r);
  p.add(Vec2(2 * r, 0), r);
  assign_masses(p, Material{2700, MassModel::disc}, 0.01);
  p.fixed[0] = p.fixed[1] = fix_x | fix_y | fix_rotation;
  sim.scene.local_damping = 0;
  sim.fixed_dt = 1e-6;
  sim.prepare();
  sim.begin_phase();
  BondSelection sel;
  sel.gap = 1e-12;
  Random rng(1);
  REQUIRE(sim.contacts->install_bonds(sim.scene, sel, rng) == 1);

  // Shear: disc j moves 1 µm along s = (0, 1) and the discs turn in opposite senses by 1e-3 rad in all (pure
  // rolling, no slip), in 100 steps.
  Motion m;
  m.set = [&](Scene& s) {
    s.particles.vel[1] = Vec2(0, 1e-8 / s.dt);
    s.particles.omega[0] = -0.5e-5 / s.dt;
    s.particles.omega[1] = 0.5e-5 / s.dt;
  };
  Motion still;
  still.set = [](Scene& s) {
    for (int q = 0; q < 2; ++q) s.particles.vel[q].setZero(), s.particles.omega[q] = 0;
  };
  for (int k = 0; k < 100; ++k) sim.step({&m});
  sim.step({&still});  // the forces of a step see the motion of the step before: one more, at rest
  sim.step({&still});
  const ContactForce before = sim.contacts->probe().pair_force(0);
  const Vec2 force_j = p.force[1];
  // Signs: j moved along +s, so the contact pushes it back along −s; j turned positive, the moment on j is
  // negative; the torque on i from the shear force is −r_i·F_s.
  CHECK(before.fs == Approx(-4.0e6 * 1e-6).epsilon(1e-6));  // to the second-order turn of the normal
  CHECK(force_j.y() == Approx(before.fs).epsilon(1e-6));
  CHECK(before.moment < 0);
  CHECK(p.torque[0] == Approx(-r * before.fs - before.moment).epsilon(1e-9));

  // Rigid rotation through 90° about the midpoint: positions follow exact rotations, both discs spin at Ω.
  const int steps = 20000;
  const double omega = (std::numbers::pi / 2) / (steps * sim.scene.dt);
  m.set = [&](Scene& s) {
    Vec2 c = 0.5 * (s.particles.pos[0] + s.particles.pos[1]);
    const double a = omega * s.dt;
    for (int q = 0; q < 2; ++q) {
      Vec2 d = s.particles.pos[q] - c;
      Vec2 next = c + Vec2(std::cos(a) * d.x() - std::sin(a) * d.y(), std::sin(a) * d.x() + std::cos(a) * d.y());
      s.particles.vel[q] = (next - s.particles.pos[q]) / s.dt;
      s.particles.omega[q] = omega;
    }
  };
  for (int k = 0; k < steps; ++k) sim.step({&m});
  sim.step({&still});  // forces at the final orientation
  sim.step({&still});
  const ContactForce after = sim.contacts->probe().pair_force(0);
  INFO("shear force " << before.fs << " -> " << after.fs << ", moment " << before.moment << " -> " << after.moment);
  CHECK(after.fs == Approx(before.fs).epsilon(1e-3));
  CHECK(after.moment == Approx(before.moment).epsilon(1e-9));
  CHECK(after.fn == Approx(before.fn).margin(1e-3 * std::abs(before.fs)));
  // The force on j turned with the pair: what pointed along −y now points along +x.
  CHECK(p.force[1].x() == Approx(-force_j.y()).epsilon(1e-3));
  CHECK(std::abs(p.force[1].y()) < 1e-3 * std::abs(force_j.y()));
}

TEST_CASE("contact-law assignment: named walls get their own parameters", "[walls]") {
  // A scenario's `wall_contact_law: [{walls: [top], friction: 0}]`: one disc slides on the bottom wall
  // (friction 0.5), one under the top wall (frictionless).
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0.5}");
  const auto* e = Catalog::get().contact_laws.find("linear");
  sim.contacts->set_wall_params({"top"}, e->table.read(test::yaml("{kn: 1.0e6, friction: 0}")), 1.0);
  Particles& p = sim.scene.particles;
  const double r = 0.01;
  p.add(Vec2(0.1, r - 1e-5), r);    // pressed 10 µm into the bottom wall
  p.add(Vec2(0.3, 0.2 - r + 1e-5), r);  // and into the top wall
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  for (int q = 0; q < 2; ++q) {
    p.fixed[q] = fix_x | fix_y | fix_rotation;
    p.vel[q] = Vec2(0.01, 0);  // sliding along the walls
  }
  sim.scene.walls = make_box(0, 0.4, 0, 0.2, 0.1);
  sim.scene.local_damping = 0;
  sim.prepare();
  sim.begin_phase();
  for (int k = 0; k < 200; ++k) sim.step({});
  const Wall& bottom = sim.scene.walls[size_t(sim.scene.wall_index("bottom"))];
  const Wall& top = sim.scene.walls[size_t(sim.scene.wall_index("top"))];
  CHECK(bottom.force.y() == Approx(-10.0).epsilon(1e-3));  // kn·δ = 1e6 · 10 µm, pushing the wall down
  CHECK(std::abs(bottom.force.x()) == Approx(5.0).epsilon(1e-3));  // sliding: μ·F_n
  CHECK(top.force.y() == Approx(10.0).epsilon(1e-3));
  CHECK(top.force.x() == 0.0);  // frictionless
}

namespace {

// Two pressed pairs of discs, (0, 1) and (2, 3), sliding at the same rate under `sim.contacts` (linear, μ 0.5);
// `mark` singles out the first pair for a parameter rule. Returns each pair's normal and shear force in its
// own contact frame (the pairs have turned a little as they slid).
std::array<std::pair<double, double>, 2> slide_two_pairs(Simulation& sim, const std::function<void(Simulation&)>& mark) {
  Particles& p = sim.scene.particles;
  const double r = 0.01, overlap = 1e-5;
  for (double y : {0.0, 0.1}) {
    p.add(Vec2(0, y), r);
    p.add(Vec2(2 * r - overlap, y), r);
  }
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  mark(sim);
  for (size_t q = 0; q < 4; ++q) p.fixed[q] = fix_x | fix_y | fix_rotation;
  p.vel[1] = p.vel[3] = Vec2(0, 1e-3);  // the second disc of each pair slides ~35 µm along the contact
  sim.scene.local_damping = 0;
  sim.prepare();
  sim.begin_phase();
  for (int k = 0; k < 50; ++k) sim.step({});
  p.vel[1] = p.vel[3] = Vec2::Zero();
  sim.step({});  // forces evaluated where the discs now are
  auto frame = [&](size_t a, size_t b) {
    Vec2 n = (p.pos[b] - p.pos[a]).normalized();
    return std::pair{p.force[b].dot(n), p.force[b].dot(perp(n))};
  };
  return {frame(0, 1), frame(2, 3)};
}

}  // namespace

TEST_CASE("contact-law assignment: pairs inside a group get the group's parameters", "[groups]") {
  // The pair whose discs are both in group 0 is frictionless.
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0.5}");
  const auto* e = Catalog::get().contact_laws.find("linear");
  sim.contacts->set_group_params(1, e->table.read(test::yaml("{kn: 1.0e6, friction: 0}")), 1.0);
  const auto forces = slide_two_pairs(sim, [](Simulation& s) { s.scene.particles.groups[0] = s.scene.particles.groups[1] = 1; });
  const auto [fn_group, fs_group] = forces[0];
  const auto [fn_default, fs_default] = forces[1];
  CHECK(fn_group == Approx(10.0).epsilon(0.01));
  CHECK(std::abs(fs_group) < 1e-12);                                     // group pair: frictionless
  CHECK(std::abs(fs_default) == Approx(0.5 * fn_default).epsilon(1e-9));  // default pair: sliding at μ·F_n
}

TEST_CASE("contact-law assignment: pairs across a closed flaw get the flaw's parameters, others keep the law's", "[groups][flaws]") {
  // A closed flaw (a vertical segment) lies between the discs of the first pair only.
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0.5}");
  const auto* e = Catalog::get().contact_laws.find("linear");
  sim.contacts->set_flaw_params({"joint"}, e->table.read(test::yaml("{kn: 1.0e6, friction: 0.1}")), 1.0);
  const auto forces = slide_two_pairs(sim, [](Simulation& s) {
    Flaw joint;
    joint.name = "joint";
    joint.closed = true;
    joint.centre = Vec2(0.01, 0);
    joint.length = 0.02;
    joint.angle = M_PI / 2;
    s.scene.flaws.push_back(joint);
    ++s.scene.groups_version;
  });
  const auto [fn_flaw, fs_flaw] = forces[0];
  const auto [fn_default, fs_default] = forces[1];
  CHECK(fn_flaw == Approx(10.0).epsilon(0.01));
  CHECK(std::abs(fs_flaw) == Approx(0.1 * fn_flaw).epsilon(1e-9));        // across the flaw: its friction
  CHECK(std::abs(fs_default) == Approx(0.5 * fn_default).epsilon(1e-9));  // beside it: the law's
}

TEST_CASE("flaw geometry: crossing, on-line centres, distance and the pair's ligament and bridging angle", "[flaws]") {
  Flaw f;
  f.centre = Vec2(0, 0);
  f.length = 2;
  f.aperture = 0.2;
  f.angle = 0;
  CHECK(f.crosses(Vec2(0, -1), Vec2(0, 1)));
  CHECK_FALSE(f.crosses(Vec2(2, -1), Vec2(2, 1)));     // beyond a tip
  CHECK_FALSE(f.crosses(Vec2(0, 0.1), Vec2(0, 1)));    // both above
  // A centre exactly on the line crosses from either side alike; a segment along the line does not cross.
  CHECK(f.crosses(Vec2(0.5, 0), Vec2(0.5, 1)));
  CHECK(f.crosses(Vec2(0.5, 0), Vec2(0.5, -1)));
  CHECK_FALSE(f.crosses(Vec2(-0.5, 0), Vec2(0.5, 0)));
  CHECK(f.distance(Vec2(0, 0.05)) == 0);
  CHECK(f.distance(Vec2(0, 0.5)) == Approx(0.4));
  CHECK(f.distance(Vec2(1.5, 0)) == Approx(0.4));
  Flaw g = f;
  g.centre = Vec2(3, 4);  // tips (2, 4) and (4, 4): inner tips f's (1, 0) and g's (2, 4)
  const FlawPairGeometry pg = flaw_pair_geometry(f, g);
  CHECK(pg.inner_tip_a == 1);
  CHECK(pg.inner_tip_b == 0);
  CHECK(pg.ligament == Approx(std::sqrt(17.0)));
  CHECK(pg.bridging_angle == Approx(std::atan2(4.0, 1.0) * 180 / M_PI));
  CHECK(pg.overlap == Approx(-1.0));  // a horizontal gap of 1
  CHECK(pg.spacing == Approx(4.0));
}

TEST_CASE("groups: a bond installer bonds only pairs inside its groups", "[groups]") {
  auto sc = Scenario::build(test::yaml(R"(
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 10, rows: 10, radius: 1 mm}
phases:
  - name: bond
    modifiers:
      - {kind: group, name: core, x_min: 0, x_max: 10 mm, y_min: 0, y_max: 20 mm}
      - {kind: bond_installer, groups: [core]}
    stop: {steps: 1}
)"));
  RunOptions opt;
  opt.quiet = true;
  RunResult r = sc.run(opt);
  // Touching pairs of the lattice with both centres left of x = 10 mm.
  const Particles& p = sc.simulation().scene.particles;
  size_t expected = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j)
      if ((p.pos[j] - p.pos[i]).norm() < p.radius[i] + p.radius[j] + 1e-9 && p.pos[i].x() <= 0.01 && p.pos[j].x() <= 0.01)
        ++expected;
  CHECK(expected > 50);
  CHECK(r.final.bonds_intact == expected);
}
