// A long-wavelength pulse in a 1D chain travels at c0 = a·√(k/m).
#include <catch2/catch.hpp>
#include <cmath>

#include "verification/chain.hpp"

using namespace rockdem;

TEST_CASE("waves: a long pulse crosses 50 spacings at a·sqrt(k/m) within 1 %", "[waves]") {
  test::Chain c;
  const int n = 160;
  test::build_chain(c, n, 1e4, 0.01);
  Particles& p = c.sim.scene.particles;
  const double a = c.spacing, c0 = a * std::sqrt(c.k / c.m);
  const double width = 8 * a, x0 = 40 * a, amp = 1e-4;
  std::vector<double> x_rest(n);
  for (int i = 0; i < n; ++i) {
    x_rest[i] = p.pos[i].x();
    double xi = x_rest[i] - x0;
    double g = amp * std::exp(-xi * xi / (2 * width * width));
    p.pos[i].x() += g;
    p.vel[i].x() = c0 * g * xi / (width * width);  // v = −c0·u'(x): travels toward +x only
  }
  c.sim.fixed_dt = 0.02 * std::sqrt(c.m / c.k);
  c.sim.prepare();
  c.sim.begin_phase();
  const int from = 60, to = 110;  // 50 spacings apart, both well ahead of the start and before the wall
  double t_from = -1, t_to = -1, peak_from = 0, peak_to = 0;
  const double t_end = 1.5 * (to - 40) * a / c0;
  while (c.sim.scene.time < t_end) {
    c.sim.step({});
    double u_from = p.pos[from].x() - x_rest[from], u_to = p.pos[to].x() - x_rest[to];
    if (u_from > peak_from) { peak_from = u_from; t_from = c.sim.scene.time; }
    if (u_to > peak_to) { peak_to = u_to; t_to = c.sim.scene.time; }
  }
  REQUIRE(t_from > 0);
  REQUIRE(t_to > t_from);
  double speed = (to - from) * a / (t_to - t_from);
  INFO("measured " << speed << ", expected " << c0);
  CHECK(speed == Approx(c0).epsilon(0.01));
  CHECK(peak_to == Approx(amp).epsilon(0.05));  // the pulse keeps its shape: little dispersion
}
