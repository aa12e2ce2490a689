// The default scenario on a small specimen (a few hundred discs), end to end through the command line:
// physically sane series, identical results for the same seed, and a specimen that reloads bit for bit.
#include <catch2/catch.hpp>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

#include "framework/hdf5_io.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

const std::string scenario = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/biaxial_granular.yaml";
// About 480 discs: the default scenario, scaled down.
const std::string small = " --set specimen.width=20mm --set specimen.height=40mm";

// Runs the small biaxial test once per test binary and shares its folder.
const std::string& small_run() {
  static const std::string dir = [] {
    std::string out = test::temp_dir("biaxial_small");
    auto r = test::run_cli("run " + scenario + small + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return out;
  }();
  return dir;
}

}  // namespace

TEST_CASE("biaxial: the run folder holds every promised file", "[e2e]") {
  const std::string& dir = small_run();
  for (const char* f : {"config.resolved.yaml", "series.csv", "run.h5", "specimen.h5", "log.txt"})
    CHECK(std::filesystem::exists(dir + "/" + f));
  for (const auto& e : std::filesystem::directory_iterator(dir)) CHECK(e.path().extension() != ".part");
  std::string resolved = test::read_text(dir + "/config.resolved.yaml");
  CHECK_THAT(resolved, Catch::Contains("seed: 42"));
  CHECK_THAT(resolved, Catch::Contains("rockdem_version:"));
  CHECK_THAT(resolved, Catch::Contains("growth_steps: 2000"));  // a default, filled in
}

TEST_CASE("biaxial: confining stress held, positive peak, dilation after the peak", "[e2e]") {
  test::Series s = test::read_series(small_run() + "/series.csv");
  double peak = -1e300, eps_peak = 0, vol_at_peak = 0, vol_end = 0, worst_confinement = 0;
  size_t shear_rows = 0;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    if (s.rows[k][0] != "shear") continue;
    ++shear_rows;
    double q = s.num(k, "deviatoric_stress[Pa]"), eps = s.num(k, "axial_strain[-]");
    if (eps > 0.005)  // after the platens have taken up the load
      worst_confinement = std::max(worst_confinement, std::abs(s.num(k, "lateral_stress[Pa]") - 1e6) / 1e6);
    if (q > peak) {
      peak = q;
      eps_peak = eps;
      vol_at_peak = s.num(k, "volumetric_strain[-]");
    }
    vol_end = s.num(k, "volumetric_strain[-]");
  }
  REQUIRE(shear_rows > 20);
  INFO("peak q " << peak << " Pa at strain " << eps_peak << "; volumetric strain at peak " << vol_at_peak
                 << ", at end " << vol_end << "; worst confinement error " << worst_confinement);
  CHECK(worst_confinement < 0.02);
  CHECK(peak > 0.2e6);  // a frictional packing at 1 MPa carries a deviator of a fraction of it at least
  CHECK(eps_peak < 0.1);
  CHECK(vol_end < vol_at_peak);  // compression positive: it dilates after the peak
  // The final row reached the stop condition.
  CHECK(s.num(s.rows.size() - 1, "axial_strain[-]") >= 0.1);
}

TEST_CASE("determinism: the same scenario and seed give identical files", "[e2e][slow]") {
  std::string out = test::temp_dir("biaxial_again");
  auto r = test::run_cli("run " + scenario + small + " --quiet --out " + out);
  REQUIRE(r.status == 0);
  CHECK(test::read_text(out + "/series.csv") == test::read_text(small_run() + "/series.csv"));
  // A different seed gives a different specimen.
  std::string other = test::temp_dir("biaxial_seed");
  auto r2 = test::run_cli("run " + scenario + small + " --set seed=43 --set phases.1.stop.axial_strain=0.001 --quiet --out " + other);
  REQUIRE(r2.status == 0);
  CHECK(test::read_text(other + "/series.csv").substr(0, 2000) != test::read_text(small_run() + "/series.csv").substr(0, 2000));
}

TEST_CASE("specimen: save then load reproduces the state bit for bit", "[e2e][restart]") {
  const std::string file = small_run() + "/specimen.h5";
  Simulation a;
  a.contacts = test::make_law("linear", "{modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}");
  std::string note;
  load_state(file, a, note);
  CHECK(note.empty());
  std::string copy = test::temp_dir("specimen_copy.h5");
  save_state(copy, a);
  Simulation b;
  b.contacts = test::make_law("linear", "{modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}");
  load_state(copy, b, note);
  const Particles &pa = a.scene.particles, &pb = b.scene.particles;
  REQUIRE(pa.size() == pb.size());
  REQUIRE(pa.size() > 300);
  CHECK(std::memcmp(pa.pos.data(), pb.pos.data(), pa.size() * sizeof(Vec2)) == 0);
  CHECK(std::memcmp(pa.vel.data(), pb.vel.data(), pa.size() * sizeof(Vec2)) == 0);
  CHECK(pa.omega == pb.omega);
  CHECK(pa.mass == pb.mass);
  CHECK(pa.radius == pb.radius);
  auto ca = a.contacts->save(false), cb = b.contacts->save(false);
  CHECK(ca.first == cb.first);
  CHECK(ca.values == cb.values);
  CHECK(a.scene.walls.size() == 4);
  CHECK(a.scene.walls[3].a == b.scene.walls[3].a);
}

TEST_CASE("specimen: a run started from the saved specimen continues exactly as the uninterrupted run", "[e2e][restart][slow]") {
  // The shear phase alone, started from the specimen the full run saved after consolidation.
  std::string out = test::temp_dir("biaxial_resumed");
  std::string specimen = small_run() + "/specimen.h5";
  auto r = test::run_cli("run " + scenario + small + " --set 'specimen={packer: load, file: " + specimen +
                         ", reset_clock: false}' --set 'phases=[" +
                         "{name: shear, controllers: [{kind: servo_wall, walls: [left, right], stress: 1 MPa, gain: 0.9}," +
                         " {kind: platen, walls: [top, bottom], velocity: 0.05 m/s}], stop: {axial_strain: 0.10}}]'" +
                         " --quiet --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  test::Series full = test::read_series(small_run() + "/series.csv");
  test::Series resumed = test::read_series(out + "/series.csv");
  std::vector<std::vector<std::string>> full_shear;
  for (auto& row : full.rows)
    if (row[0] == "shear") full_shear.push_back(row);
  REQUIRE(resumed.rows.size() == full_shear.size());
  for (size_t k = 0; k < full_shear.size(); ++k) REQUIRE(resumed.rows[k] == full_shear[k]);
}

TEST_CASE("determinism: 1, 2 and 3 threads give bit-identical states", "[e2e][threads]") {
  // The 10,000-disc benchmark scene, large enough for the threaded contact pass to split the work. Three threads
  // (on any core count): a middle chunk owns discs that a higher chunk leaves slots for, and walls go three ways.
  const std::string bench = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/bench/granular_10k.yaml";
  std::vector<std::vector<Vec2>> positions;
  std::vector<std::string> series;
  for (int threads : {1, 2, 3}) {
    std::string out = test::temp_dir("threads_" + std::to_string(threads));
    auto r = test::run_cli("run " + bench + " --set phases.0.stop.steps=400 --set recorders.0.every=50 --threads " +
                           std::to_string(threads) + " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    positions.push_back(test::load_saved_scene(out + "/run.h5").particles.pos);
    series.push_back(test::read_text(out + "/series.csv"));
  }
  REQUIRE(positions[0].size() == 10000);
  for (size_t k = 1; k < positions.size(); ++k) {
    CHECK(std::memcmp(positions[0].data(), positions[k].data(), positions[0].size() * sizeof(Vec2)) == 0);
    CHECK(series[0] == series[k]);
  }
}

TEST_CASE("restart: bonds partly broken, saved, loaded and continued — identical to the uninterrupted run", "[e2e][restart][bonds][slow]") {
  // The bonded benchmark scene: the first phase bonds and loads until some bonds have broken, then saves.
  const std::string bench = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/bench/bonded_10k.yaml";
  const std::string more = "{name: more, controllers: [{kind: platen, walls: top, velocity: 0.5}], stop: {steps: 600}}";
  std::string full = test::temp_dir("bonded_full");
  auto r1 = test::run_cli("run " + bench + " --quiet --out " + full + " --set recorders.0.every=100 --set 'phases=[" +
                          "{name: load, modifiers: [{kind: bond_installer, gap: 0.001}], controllers: [{kind: platen, " +
                          "walls: top, velocity: 0.5}], stop: {steps: 3000}, save_specimen: specimen.h5}, " + more + "]'");
  INFO(r1.output);
  REQUIRE(r1.status == 0);
  std::string resumed = test::temp_dir("bonded_resumed");
  auto r2 = test::run_cli("run " + bench + " --quiet --out " + resumed + " --set recorders.0.every=100" +
                          " --set 'specimen={packer: load, file: " + full + "/specimen.h5, reset_clock: false}'" +
                          " --set 'phases=[" + more + "]'");
  INFO(r2.output);
  REQUIRE(r2.status == 0);
  test::Series a = test::read_series(full + "/series.csv"), b = test::read_series(resumed + "/series.csv");
  std::vector<std::vector<std::string>> a_more;
  for (auto& row : a.rows)
    if (row[0] == "more") a_more.push_back(row);
  REQUIRE(a_more.size() == b.rows.size());
  for (size_t k = 0; k < b.rows.size(); ++k) REQUIRE(a_more[k] == b.rows[k]);
  // Some bonds had broken before the save, and more broke after it: the restart carried bond state.
  const double broken_at_save = a_more.front()[size_t(a.col("bonds_broken[-]"))] == "0" ? 0 : 1;
  CHECK(broken_at_save == 1);
  CHECK(a.num(a.rows.size() - 1, "bonds_broken[-]") > b.num(0, "bonds_broken[-]"));
  // The event streams agree: the loaded run continued the saved list.
  CHECK(test::read_text(full + "/events.csv") == test::read_text(resumed + "/events.csv"));
}

TEST_CASE("determinism: a bonded run breaks the same bonds in the same order on 1, 2 and 3 threads", "[e2e][threads][bonds]") {
  const std::string bench = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/bench/bonded_10k.yaml";
  std::vector<std::string> events, series;
  for (int threads : {1, 2, 3}) {
    std::string out = test::temp_dir("bonded_threads_" + std::to_string(threads));
    auto r = test::run_cli("run " + bench + " --set phases.0.stop.steps=3000 --threads " + std::to_string(threads) +
                           " --quiet --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    events.push_back(test::read_text(out + "/events.csv"));
    series.push_back(test::read_text(out + "/series.csv"));
  }
  CHECK(std::count(events[0].begin(), events[0].end(), '\n') > 10);  // bonds did break
  for (size_t k = 1; k < events.size(); ++k) {
    CHECK(events[0] == events[k]);
    CHECK(series[0] == series[k]);
  }
}

TEST_CASE("resume: a killed run continues from its checkpoint to the same result", "[e2e][restart][slow]") {
  std::string out = test::temp_dir("biaxial_killed");
  // Checkpoints every 2,000 steps; killed once one is in the shear phase.
  auto r = test::kill_in_phase_then_resume("run " + scenario + small + " --set checkpoint.every=2000", out, 1);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(test::read_text(out + "/series.csv") == test::read_text(small_run() + "/series.csv"));
  CHECK_FALSE(std::filesystem::exists(out + "/checkpoint.h5"));
  auto again = test::run_cli("resume " + out + " --quiet");
  CHECK(again.status == 2);  // nothing left to resume
  CHECK_THAT(again.output, Catch::Contains("no checkpoint to resume from"));
}
