// Rigid clumps against closed forms: the union's mass properties, a rigid-body impact, statics on a
// frictional plane, a bonded pair of clumps against the bonded pair of discs, and the same bytes at any
// thread count and across save and load.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "framework/clumps.hpp"
#include "framework/controller.hpp"
#include "framework/file_io.hpp"
#include "framework/hdf5_io.hpp"
#include "framework/material.hpp"
#include "framework/measure.hpp"
#include "framework/random.hpp"
#include "framework/simulation.hpp"
#include "support.hpp"

using namespace rockdem;


namespace {

constexpr double pi = std::numbers::pi;

// The lens of two discs of radius r whose centres are d apart, at (±d/2, 0): its area and its polar moment
// about the origin, by the substitution x + d/2 = r·cos φ (a smooth integrand) and Simpson's rule.
std::pair<double, double> lens(double r, double d) {
  const double top = std::acos(d / (2 * r));
  const int n = 20000;
  double area = 0, polar = 0;
  for (int k = 0; k <= n; ++k) {
    const double phi = top * k / n, w = (k == 0 || k == n ? 1 : k % 2 ? 4 : 2) * top / (3 * n);
    const double x = r * std::cos(phi) - d / 2, y = r * std::sin(phi), dx = r * std::sin(phi);
    area += w * 2 * y * dx;
    polar += w * (2 * x * x * y + 2.0 / 3.0 * y * y * y) * dx;
  }
  return {2 * area, 2 * polar};  // both halves, x < 0 and x > 0
}

Simulation two_disc_clump_scene(const std::string& law, double angle, Vec2 centre, double r, double d) {
  Simulation sim;
  sim.contacts = test::make_law("linear", law);
  Particles& p = sim.scene.particles;
  const Vec2 axis(std::cos(angle), std::sin(angle));
  p.add(centre - 0.5 * d * axis, r);
  p.add(centre + 0.5 * d * axis, r);
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  add_clump(p, sim.scene.clumps, {0, 1}, 2650, 1.0);
  return sim;
}

// Adds a fixed force to every member of every clump, split equally: a body force through a symmetric
// clump's centroid (gravity, a push).
class EvenLoad final : public Controller {
 public:
  explicit EvenLoad(Vec2 total) : total_(total) {}
  void begin(Scene&) override {}
  void end(Scene&) override {}
  std::string kind() const override { return "even_load"; }
  void apply(Scene& s) override {
    for (size_t c = 0; c < s.clumps.size(); ++c)
      for (uint32_t k = s.clumps.first[c]; k < s.clumps.first[c + 1]; ++k)
        s.particles.force[s.clumps.members[k]] += total_ / double(s.clumps.member_count(c));
  }
  std::string describe() const override { return "even load"; }

 private:
  Vec2 total_;
};

// Two-disc clumps' member discs of radius r on a grid of cols × rows cells `spacing` apart (the first cell's
// centre 3 mm from the corner), each pair `half` × r either side of its cell's centre at a random angle, with a
// random common velocity of at most `speed` per component. The clumps themselves are the caller's to make.
void add_clump_grid(Particles& p, Random& rng, int cols, int rows, double spacing, double half, double speed) {
  const double r = 1e-3;
  for (int a = 0; a < cols; ++a)
    for (int b = 0; b < rows; ++b) {
      const Vec2 c(spacing * a + 3e-3, spacing * b + 3e-3);
      const double t = rng.uniform(0, 2 * pi);
      const uint32_t k = uint32_t(p.size());
      p.add(c - half * r * Vec2(std::cos(t), std::sin(t)), r);
      p.add(c + half * r * Vec2(std::cos(t), std::sin(t)), r);
      p.vel[k] = p.vel[k + 1] = Vec2(rng.uniform(-speed, speed), rng.uniform(-speed, speed));
    }
}

}  // namespace

TEST_CASE("clumps: two overlapping discs have the mass and inertia of their exact union", "[clumps]") {
  const double r = 1.3e-3;
  for (double d : {0.2 * r, r, 1.6 * r, 1.99 * r}) {
    const auto [lens_area, lens_polar] = lens(r, d);
    const double area = 2 * pi * r * r - lens_area;
    const double polar = 2 * (0.5 * pi * r * r * r * r + pi * r * r * d * d / 4) - lens_polar;  // about the midpoint
    const UnionProperties u = union_properties({{Vec2(1.0 - d / 2, 2.0), r}, {Vec2(1.0 + d / 2, 2.0), r}});
    CHECK(u.area == Approx(area).epsilon(1e-12));
    CHECK(u.polar_moment == Approx(polar).epsilon(1e-12));
    CHECK(u.centroid.x() == Approx(1.0).epsilon(1e-14));
    CHECK(u.centroid.y() == Approx(2.0).epsilon(1e-14));
  }
  // Apart, one inside another, three in a row: sums and a disc's own values.
  const UnionProperties apart = union_properties({{Vec2(0, 0), r}, {Vec2(3 * r, 0), r}});
  CHECK(apart.area == Approx(2 * pi * r * r).epsilon(1e-13));
  CHECK(apart.polar_moment == Approx(2 * (0.5 * pi * r * r * r * r + pi * r * r * 2.25 * r * r)).epsilon(1e-13));
  const UnionProperties inside = union_properties({{Vec2(0, 0), r}, {Vec2(0.2 * r, 0), 0.5 * r}});
  CHECK(inside.area == Approx(pi * r * r).epsilon(1e-13));
  CHECK(inside.polar_moment == Approx(0.5 * pi * r * r * r * r).epsilon(1e-13));
  const UnionProperties same = union_properties({{Vec2(0, 0), r}, {Vec2(0, 0), r}});
  CHECK(same.area == Approx(pi * r * r).epsilon(1e-13));
}

TEST_CASE("clumps: members of one clump never contact each other, and a clump is one body", "[clumps]") {
  Simulation sim = two_disc_clump_scene("{kn: 1.0e6}", 0, Vec2(0, 0), 1e-3, 1e-3);
  sim.scene.local_damping = 0;
  sim.prepare();
  sim.begin_phase();
  CHECK(sim.neighbors.particle_pairs().size() == 0);
  Particles& p = sim.scene.particles;
  p.add(Vec2(5e-3, 0), 1e-3);  // a third disc, apart: a member must touch the body
  assign_mass(p, 2, Material{}, 1.0);
  CHECK_THROWS_AS(add_clump(p, sim.scene.clumps, {2, 0}, 2650, 1.0), ConfigError);
}

TEST_CASE("clumps: an off-centre impact on a wall gives the rigid-body impulse", "[clumps]") {
  // A two-disc clump tilted by 30°, falling at v onto the bottom wall, no damping, no friction: its lower
  // member strikes. For an elastic, frictionless impulse J at lever arm a (the horizontal distance from the
  // centroid to the contact): J = 2·M·v / (1 + M·a²/I), then v' = J/M − v and ω' = a·J/I.
  const double r = 1e-3, d = 1e-3, v = 0.05, tilt = pi / 6;
  Simulation sim = two_disc_clump_scene("{kn: 1.0e7, friction: 0}", tilt, Vec2(0.05, 0.0), r, d);
  Clumps& cl = sim.scene.clumps;
  Particles& p = sim.scene.particles;
  // Lower member just above the floor.
  const double lower_y = cl.pos[0].y() - 0.5 * d * std::sin(tilt);
  cl.pos[0].y() += (r + 1e-6) - lower_y;
  cl.vel[0] = Vec2(0, -v);
  sim.scene.walls = make_box(0, 0.1, 0, 0.1, 0.05);
  sim.scene.local_damping = 0;
  const double M = cl.mass[0], I = cl.inertia[0];
  const double a = -0.5 * d * std::cos(tilt);  // contact point x minus centroid x (the lower member is on the left)
  // A step of 1/200 of the contact's period, so that the leapfrog's energy error (of order (ω·dt)²) is small.
  sim.fixed_dt = 2 * pi / std::sqrt(1e7 * (1 / M + a * a / I)) / 200;
  sim.prepare();
  sim.begin_phase();
  const double ke0 = 0.5 * M * v * v;
  for (int k = 0; k < 200000 && !(cl.vel[0].y() > 0 && sim.scene.walls[size_t(sim.scene.wall_index("bottom"))].contacts == 0 && k > 10); ++k)
    sim.step({});
  const double J = 2 * M * v / (1 + M * a * a / I);
  CHECK(cl.vel[0].y() == Approx(J / M - v).epsilon(2e-3));
  CHECK(cl.omega[0] == Approx(a * J / I).epsilon(2e-3));
  CHECK(std::abs(cl.vel[0].x()) < 1e-9);
  const double ke1 = 0.5 * M * cl.vel[0].squaredNorm() + 0.5 * I * cl.omega[0] * cl.omega[0];
  CHECK(ke1 == Approx(ke0).epsilon(1e-4));
  // Members follow the body rigidly.
  CHECK((p.pos[1] - p.pos[0]).norm() == Approx(d).epsilon(1e-12));
}

TEST_CASE("clumps: a box of clumps without damping keeps its energy", "[clumps]") {
  // 60 two-disc clumps shaken in a box, frictionless: kinetic plus elastic energy stays what it was.
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0}");
  Particles& p = sim.scene.particles;
  Random rng(3);
  add_clump_grid(p, rng, 6, 10, 4e-3, 0.6, 0.5);
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  for (uint32_t k = 0; k < p.size(); k += 2) add_clump(p, sim.scene.clumps, {k, k + 1}, 2650, 1.0);
  for (size_t c = 0; c < sim.scene.clumps.size(); ++c) sim.scene.clumps.omega[c] = rng.uniform(-200, 200);
  sim.scene.walls = make_box(0, 0.025, 0, 0.041, 0.01);
  sim.scene.local_damping = 0;
  sim.dt_safety = 0.1;
  sim.prepare();
  sim.begin_phase();
  auto energy = [&] {
    const Measures m = measure(sim, StrainReference::of(sim.scene));
    return m.kinetic_energy + m.strain_energy;
  };
  const double e0 = energy();
  size_t touching = 0;
  for (int k = 0; k < 40000; ++k) {
    sim.step({});
    if (k % 1000 == 0) touching += measure(sim, StrainReference::of(sim.scene)).contacts;
  }
  CHECK(touching > 0);
  CHECK(energy() == Approx(e0).epsilon(2e-3));
}

namespace {

// A two-disc clump (members of radius r, centres d apart) lying on the floor, weighed down by W and pushed
// sideways by P through its centroid; returns the centroid's travel and the clump's turn after `steps`.
std::pair<double, double> push_on_floor(double mu, double W, double P, int steps) {
  const double r = 1e-3, d = 1e-3;
  std::ostringstream law;
  law << "{kn: 1.0e6, ks: 1.0e6, friction: " << mu << "}";
  Simulation sim = two_disc_clump_scene(law.str(), 0, Vec2(0.05, r), r, d);
  sim.scene.walls = make_box(0, 0.1, 0, 0.1, 0.05);
  sim.scene.local_damping = 0.5;
  sim.prepare();
  sim.begin_phase();
  EvenLoad load(Vec2(P, -W));
  const Vec2 x0 = sim.scene.clumps.pos[0];
  for (int k = 0; k < steps; ++k) sim.step({&load});
  return {sim.scene.clumps.pos[0].x() - x0.x(), sim.scene.clumps.angle[0]};
}

}  // namespace

TEST_CASE("clumps: on a frictional plane a clump rests, slides or tips where statics says", "[clumps]") {
  // Lying on two contacts d apart, centroid at height r = d: it slides when P > μ·W and tips over its front
  // contact when P·r > W·d/2, that is P > W/2.
  const double W = 1.0;
  const int steps = 20000;
  SECTION("μ = 0.3: rests below μ·W, slides above it, without tipping") {
    auto [rest_x, rest_turn] = push_on_floor(0.3, W, 0.25 * W, steps);
    auto [slide_x, slide_turn] = push_on_floor(0.3, W, 0.35 * W, steps);
    CHECK(std::abs(rest_x) < 1e-5);  // the shear springs' elastic give: P/(2·ks) = 0.125 mm... bounded by it
    CHECK(std::abs(rest_turn) < 1e-3);
    CHECK(slide_x > 1e-3);
    CHECK(std::abs(slide_turn) < 1e-2);
  }
  SECTION("μ = 1: rests below W/2, tips above it") {
    auto [rest_x, rest_turn] = push_on_floor(1.0, W, 0.45 * W, steps);
    auto [tip_x, tip_turn] = push_on_floor(1.0, W, 0.55 * W, steps);
    CHECK(std::abs(rest_turn) < 1e-3);
    CHECK(std::abs(rest_x) < 1e-5);
    CHECK(tip_turn < -0.05);  // it turns clockwise over its front (right) contact
  }
}

TEST_CASE("clumps: a bond between members of two clumps is the bond between two discs", "[clumps]") {
  // The two-particle test: disc B pulled from and slid along disc A, both moved rigidly; then the same with
  // A and B members of two-disc clumps whose other members point away from the contact.
  const std::string law = "{kn: 1.0e7, ks: 4.0e6, tensile_strength: 1e12 Pa, compressive_strength: 1e13 Pa, shear_strength: 1e12 Pa}";
  const double r = 1e-3;
  auto run = [&](bool clumped) {
    Simulation sim;
    sim.contacts = test::make_law("jiang_bond", law, 0.01);
    sim.scene.thickness = 0.01;
    Particles& p = sim.scene.particles;
    p.add(Vec2(0, 0), r);
    p.add(Vec2(2 * r, 0), r);
    if (clumped) {
      p.add(Vec2(-r, 0), r);
      p.add(Vec2(3 * r, 0), r);
    }
    assign_masses(p, Material{2650, MassModel::disc}, 0.01);
    if (clumped) {
      add_clump(p, sim.scene.clumps, {0, 2}, 2650, 0.01);
      add_clump(p, sim.scene.clumps, {1, 3}, 2650, 0.01);
    }
    for (uint32_t i = 0; i < p.size(); ++i) p.fixed[i] = fix_x | fix_y | fix_rotation;
    sim.scene.local_damping = 0;
    sim.fixed_dt = 1e-6;  // the same steps for both: the clumps' own critical step is smaller
    sim.prepare();
    sim.begin_phase();
    Random rng(1);
    BondSelection sel;
    sel.gap = 1e-6;
    sim.contacts->install_bonds(sim.scene, sel, rng);
    std::vector<double> history;
    for (int k = 0; k < 400; ++k) {
      const Vec2 v = k < 200 ? Vec2(1e-3, 0) : Vec2(0, 1e-3);
      for (uint32_t i : {1u, 3u})
        if (i < p.size()) p.vel[i] = v;
      sim.step({});
      history.push_back(p.force[0].x());
      history.push_back(p.force[0].y());
    }
    CHECK(sim.contacts->bond_counts().intact == 1);
    return history;
  };
  const std::vector<double> discs = run(false), clumps = run(true);
  REQUIRE(discs.size() == clumps.size());
  double largest = 0;
  for (double f : discs) largest = std::max(largest, std::abs(f));
  CHECK(largest > 0);
  for (size_t k = 0; k < discs.size(); ++k) CHECK(clumps[k] == Approx(discs[k]).margin(1e-9 * largest));
}

namespace {

// 40 × 50 two-disc clumps at random angles and speeds in a box, with friction: enough contacts for the
// threaded pass (over 1,024 pairs).
void fill_box(Simulation& sim) {
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0.5}");
  Particles& p = sim.scene.particles;
  Random rng(5);
  add_clump_grid(p, rng, 40, 50, 3.05e-3, 0.5, 0.3);
  p.add(Vec2(0.1255, 0.08), 1.2e-3);  // a free disc among the clumps
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  for (uint32_t k = 0; k + 1 < p.size(); k += 2) add_clump(p, sim.scene.clumps, {k, k + 1}, 2650, 1.0);
  sim.scene.walls = make_box(0, 0.128, 0, 0.156, 0.02);
  sim.scene.local_damping = 0.1;
}

}  // namespace

TEST_CASE("clumps: the same bytes on one and two threads and across save and load", "[clumps]") {
  auto run = [](int threads, int steps, Simulation& sim) {
    sim.threads = threads;
    for (int k = 0; k < steps; ++k) sim.step({});
  };
  Simulation one, two;
  fill_box(one);
  fill_box(two);
  for (Simulation* s : {&one, &two}) {
    s->prepare();
    s->begin_phase();
  }
  run(1, 3000, one);
  run(2, 3000, two);
  CHECK(two.contacts->probe().pair_count() > 1024);
  CHECK(state_hash(one.scene.particles) == state_hash(two.scene.particles));
  CHECK(one.scene.clumps.angle == two.scene.clumps.angle);
  // Saved, loaded into a fresh run and continued: the same as never stopping.
  const std::string path = (std::filesystem::temp_directory_path() / "rockdem_clumps_state.h5").string();
  save_state(path, one);
  Simulation again;
  again.contacts = test::make_law("linear", "{kn: 1.0e6, friction: 0.5}");
  std::string note;
  load_state(path, again, note);
  again.scene.local_damping = 0.1;
  again.prepare();
  again.invalidate_neighbors();
  REQUIRE(again.scene.clumps.size() == one.scene.clumps.size());
  CHECK(again.scene.clumps.mass == one.scene.clumps.mass);
  run(1, 2000, one);
  run(2, 2000, again);
  CHECK(state_hash(one.scene.particles) == state_hash(again.scene.particles));
  CHECK(one.scene.clumps.omega == again.scene.clumps.omega);
  std::filesystem::remove(path);
}

TEST_CASE("clumps: FIRE moves clumps as bodies and gives the same bytes on one and two threads", "[clumps][fire]") {
  Simulation one, two;
  fill_box(one);
  fill_box(two);
  for (Simulation* s : {&one, &two}) {
    s->scene.local_damping = 0;
    s->prepare();
    s->begin_phase();
    s->fire.emplace(s->scene.dt);
  }
  const StrainReference ref = StrainReference::of(one.scene);
  const double before = measure(one, ref).kinetic_energy;
  one.threads = 1;
  two.threads = 2;
  for (int k = 0; k < 3000; ++k) one.step({}), two.step({});
  CHECK(state_hash(one.scene.particles) == state_hash(two.scene.particles));
  CHECK(one.scene.clumps.omega == two.scene.clumps.omega);
  CHECK(one.fire->uphill_steps() == two.fire->uphill_steps());
  CHECK(one.fire->uphill_steps() > 0);
  // Rigid: a clump's members keep their distance.
  const Particles& p = one.scene.particles;
  for (size_t c = 0; c < one.scene.clumps.size(); ++c) {
    const uint32_t a = one.scene.clumps.members[one.scene.clumps.first[c]], b = one.scene.clumps.members[one.scene.clumps.first[c] + 1];
    CHECK((p.pos[a] - p.pos[b]).norm() == Approx(1e-3).epsilon(1e-9));
  }
  CHECK(measure(one, ref).kinetic_energy < before);
}
