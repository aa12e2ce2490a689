// An undamped, frictionless, elastic assembly keeps kinetic + strain energy constant: no drift, only the
// bounded O(Δt²) oscillation of the leapfrog scheme.
#include <catch2/catch.hpp>
#include <cmath>

#include "framework/measure.hpp"
#include "framework/random.hpp"
#include "support.hpp"

using namespace rockdem;

TEST_CASE("energy: an elastic frictionless assembly conserves kinetic + strain energy", "[energy]") {
  Catalog::get();
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e6, ks: 0, friction: 0}");
  Particles& p = sim.scene.particles;
  // Hexagonal lattice of 12 × 12 touching discs in a box with room to spare; random velocities start
  // collisions everywhere, contacts open and close.
  const double r = 0.01, dy = std::sqrt(3.0) * r;
  for (int row = 0; row < 12; ++row)
    for (int col = 0; col < 12; ++col) p.add(Vec2(r + 2 * r * col + (row % 2 ? r : 0), r + dy * row), r);
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  sim.scene.walls = make_box(-3 * r, 2 * r * 12 + 4 * r, -3 * r, 2 * r + dy * 11 + 3 * r, 0.05);
  Random rng(7);
  for (auto& v : p.vel) v = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.5;
  sim.scene.local_damping = 0;
  sim.dt_safety = 0.1;
  sim.prepare();
  sim.begin_phase();
  StrainReference ref = StrainReference::of(sim.scene);
  // Leapfrog velocities live half a step off the positions: the kinetic energy at the positions' time uses
  // the mean of the velocities either side, which costs one more step per evaluation.
  auto energy = [&] {
    Measures m = measure(sim, ref);
    std::vector<Vec2> before = p.vel;
    sim.step({});
    double ke = 0;
    for (size_t i = 0; i < p.size(); ++i) ke += 0.5 * p.mass[i] * (0.5 * (before[i] + p.vel[i])).squaredNorm();
    return ke + m.strain_energy;
  };
  const double e0 = energy();
  const int steps = 40000, every = 100;
  std::vector<double> trace;
  double worst = 0;
  for (int n = 1; n <= steps; ++n) {
    sim.step({});
    if (n % every == 0) {
      double e = energy();
      trace.push_back(e);
      worst = std::max(worst, std::abs(e - e0) / e0);
    }
  }
  const size_t tenth = trace.size() / 10;
  double first = 0, last = 0;
  for (size_t k = 0; k < tenth; ++k) {
    first += trace[k] / double(tenth);
    last += trace[trace.size() - 1 - k] / double(tenth);
  }
  INFO("largest relative excursion " << worst << ", drift " << (last - first) / e0);
  CHECK(worst < 5e-3);
  CHECK(std::abs(last - first) / e0 < 1e-3);
  // Many contacts formed and broke: this is not a trivial free flight.
  CHECK(sim.neighbors.builds() > 1);
}
