// Explicit integration of a stiff chain: bounded at 0.9 of the critical step √(m/k), stopped with a clear
// message above it — never NaN.
#include <catch2/catch.hpp>
#include <cmath>

#include "verification/chain.hpp"

using namespace rockdem;

namespace {
double run_chain(double dt_fraction, int steps) {
  test::Chain c;
  test::build_chain(c, 40, 1e8, 1e-3);
  Particles& p = c.sim.scene.particles;
  for (size_t i = 0; i < p.size(); ++i) p.vel[i].x() = 1e-3 * std::sin(1.7 * double(i));
  c.sim.fixed_dt = dt_fraction * std::sqrt(c.m / c.k);
  c.sim.prepare();
  c.sim.begin_phase();
  std::vector<double> x0(p.size());
  for (size_t i = 0; i < p.size(); ++i) x0[i] = p.pos[i].x();
  double worst = 0;
  for (int n = 0; n < steps; ++n) {
    c.sim.step({});
    for (size_t i = 0; i < p.size(); ++i) worst = std::max(worst, std::abs(p.pos[i].x() - x0[i]));
  }
  return worst;
}
}  // namespace

TEST_CASE("stability: a stiff chain stays bounded at 0.9 of the critical step", "[stability]") {
  double worst = run_chain(0.9, 20000);
  // The initial velocities alone move a disc by about v/ω ≈ 1e-7 m; bounded means it stays of that order.
  CHECK(std::isfinite(worst));
  CHECK(worst < 1e-6);
}

TEST_CASE("stability: above the critical step the run stops with an instability message", "[stability]") {
  try {
    run_chain(1.5, 20000);
    FAIL("the unstable run was not stopped");
  } catch (const SimulationError& e) {
    CHECK_THAT(e.what(), Catch::Contains("unstable"));
    CHECK_THAT(e.what(), Catch::Contains("time step"));
  }
}

TEST_CASE("stability: the command line reports instability with exit status 1 and no NaN in the output", "[stability][cli]") {
  std::string out = test::temp_dir("unstable");
  auto r = test::run_cli(std::string("run ") + ROCKDEM_TESTS_DIR +
                         "/../scenarios/biaxial_granular.yaml --quiet --out " + out +
                         " --set specimen.width=10mm --set specimen.height=20mm --set integration.timestep=2e-5");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("unstable"));
  std::string series = test::read_text(out + "/series.csv");
  CHECK(series.find("nan") == std::string::npos);
  CHECK(series.find("inf") == std::string::npos);
  CHECK(std::filesystem::exists(out + "/run.h5"));
}
