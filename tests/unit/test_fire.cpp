// FIRE (framework/fire.hpp) against a closed form: a compressed chain of equal discs between two fixed walls
// is at rest when every contact carries the same force; FIRE and damped dynamics both reach it, FIRE in fewer
// steps (the chain's slowest mode is its longest wave, which local damping slows most).
#include <catch2/catch.hpp>

#include <cmath>

#include "framework/measure.hpp"
#include "framework/random.hpp"
#include "framework/material.hpp"
#include "framework/simulation.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

constexpr int chain = 200;
constexpr double r = 1e-3;

// 200 discs on the x axis between walls at x = 0 and x = L, L shorter than the chain by 0.1 % of its length,
// their centres displaced at random by up to 2 % of a radius; y and rotation held (a straight chain).
void compressed_chain(Simulation& sim, bool fire) {
  sim.contacts = test::make_law("linear", "{kn: 1.0e7, friction: 0}");
  Particles& p = sim.scene.particles;
  Random rng(3);
  const double length = 2 * r * chain * (1 - 1e-3);
  const double spacing = (length - 2 * r) / (chain - 1);
  for (int k = 0; k < chain; ++k) {
    p.add(Vec2(r + k * spacing + 0.02 * r * (2 * rng.uniform() - 1), 0), r);
    p.fixed.back() = fix_y | fix_rotation;
  }
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  sim.scene.walls = make_box(0, length, -r, r, 0.01);
  sim.scene.local_damping = fire ? 0 : 0.7;
  sim.prepare();
  sim.begin_phase();
  if (fire) sim.fire.emplace(sim.scene.dt);
}

// Steps until the unbalanced-force ratio falls below `tolerance` (checked every 10 steps), at most `limit`.
int settle(Simulation& sim, double tolerance, int limit) {
  const StrainReference ref = StrainReference::of(sim.scene);
  for (int n = 10; n <= limit; n += 10) {
    for (int k = 0; k < 10; ++k) sim.step({});
    if (measure(sim, ref).unbalanced_ratio < tolerance) return n;
  }
  return limit + 1;
}

}  // namespace

TEST_CASE("fire: a compressed chain comes to rest with equal contact forces, in fewer steps than damped dynamics", "[fire]") {
  Simulation fired, damped;
  compressed_chain(fired, true);
  compressed_chain(damped, false);
  const int limit = 400000;
  const int fire_steps = settle(fired, 1e-8, limit);
  const int damped_steps = settle(damped, 1e-8, limit);
  INFO("FIRE " << fire_steps << " steps, damped dynamics " << damped_steps << " steps; FIRE went uphill "
               << fired.fire->uphill_steps() << " times");
  REQUIRE(fire_steps <= limit);
  REQUIRE(damped_steps <= limit);
  CHECK(fire_steps < damped_steps);
  CHECK(fired.fire->uphill_steps() > 0);  // the velocity resets acted
  // At rest every disc–disc contact carries the force of the chain: equal spacing of the centres.
  const Particles& p = fired.scene.particles;
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k + 1 < chain; ++k) {
    const double gap = p.pos[k + 1].x() - p.pos[k].x();
    lo = std::min(lo, gap), hi = std::max(hi, gap);
  }
  const double overlap = 2 * r - 0.5 * (lo + hi);
  REQUIRE(overlap > 0);
  INFO("overlap " << overlap << " m, spread of the gaps " << hi - lo << " m");
  CHECK((hi - lo) / overlap < 1e-5);  // each overlap equal to 1e-5 of itself
  // The static state is unique (no friction): damped dynamics found the same places.
  for (int k = 0; k < chain; ++k) CHECK(std::abs(p.pos[k].x() - damped.scene.particles.pos[k].x()) < 1e-3 * overlap);
}
