// Hard cases: each either stays accurate within a stated bound, or stops at once with exit status 1 (or is
// refused with 2) and a diagnosis that names the cause and the fix. scenarios/bench/README.md's hard-case table lists them.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>

#include "framework/contact_model.hpp"
#include "framework/material.hpp"
#include "framework/simulation.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

const std::string lattice = std::string(ROCKDEM_TESTS_DIR) + "/hard_cases/lattice.yaml";

test::CliResult run_case(const std::string& name, const std::string& sets) {
  return test::run_cli("run " + lattice + " --quiet --out " + test::temp_dir("hard_" + name) + " " + sets);
}

double log_dt(const std::string& dir) {
  const std::string log = test::read_text(dir + "/log.txt");
  std::smatch m;
  REQUIRE(std::regex_search(log, m, std::regex("dt = ([0-9.eE+-]+) s")));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("hard cases: a platen at rest is refused before anything runs", "[hard]") {
  for (const char* set : {"phases.0.controllers.0.velocity=0", "'phases.0.controllers=[{kind: platen, walls: [top], strain_rate: 0}]'"}) {
    auto r = test::run_cli("check " + lattice + " --set " + set);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("a platen at rest does not load the specimen"));
  }
}

TEST_CASE("hard cases: an absurd or non-finite modulus is refused; a time step too small for the loading stops at once", "[hard]") {
  for (const char* value : {"1e300", ".nan", "1e15"}) {
    auto r = test::run_cli("check " + lattice + " --set contact_law.modulus=" + value);
    INFO(value << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains("contact_law.modulus"));
  }
  // The stiffest modulus allowed with a creeping platen: ten million steps would not reach the strain.
  const auto t0 = std::chrono::steady_clock::now();
  auto r = run_case("slow", "--set contact_law.modulus=1e14 --set phases.0.controllers.0.velocity=1e-6");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("more than max_steps"));
  CHECK_THAT(r.output, Catch::Contains("check the stiffness and the density"));
  CHECK(seconds < 10);
}

TEST_CASE("hard cases: kn/ks of 100 and of 0.01 run stably to their strain", "[hard]") {
  for (const char* ratio : {"100", "0.01"}) {
    auto r = run_case(std::string("ratio_") + ratio, std::string("--set contact_law.stiffness_ratio=") + ratio);
    INFO("kn/ks = " << ratio << ": " << r.output);
    CHECK(r.status == 0);
  }
}

TEST_CASE("hard cases: density 1e-3 and 1e6 kg/m^3: the time step follows √ρ and the quasi-static response is the same", "[hard]") {
  std::vector<double> dt, stress;
  for (const char* rho : {"1e-3", "1e6"}) {
    const std::string out = test::temp_dir(std::string("hard_density_") + rho);
    // The platen speed scales with 1/√ρ so both runs take the same steps (the same inertial number).
    const double v = 0.05 * std::sqrt(2650.0 / std::stod(rho));
    auto r = test::run_cli("run " + lattice + " --quiet --out " + out + " --set material.density=" + rho +
                           " --set phases.0.controllers.0.velocity=" + std::to_string(v));
    INFO(rho << ": " << r.output);
    REQUIRE(r.status == 0);
    dt.push_back(log_dt(out));
    test::Series s = test::read_series(out + "/series.csv");
    stress.push_back(s.num(s.rows.size() - 1, "axial_stress[Pa]"));
  }
  CHECK(dt[1] / dt[0] == Approx(std::sqrt(1e9)).epsilon(1e-5));  // the log prints six digits
  CHECK(stress[1] == Approx(stress[0]).epsilon(0.01));
}

TEST_CASE("hard cases: r_max/r_min = 10 packs, settles and loads stably", "[hard]") {
  const std::string out = test::temp_dir("hard_polydisperse");
  auto r = test::run_cli("run " + std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/biaxial_granular.yaml --quiet --out " + out +
                         " --set specimen.width=12mm --set specimen.height=24mm --set specimen.r_min=0.1mm --set specimen.r_max=1mm"
                         " --set phases.1.stop.axial_strain=0.002");
  INFO(r.output);
  CHECK(r.status == 0);
}

TEST_CASE("hard cases: a rotational stiffness above the translational one sets the critical time step", "[hard]") {
  // Two bonded discs, B = 3 r̄: k_m = kn·B²/12 = 0.75·kn·r², I = ½·m·r², so √(I/(ks·r² + k_m)) is below √(m/kn).
  Simulation sim;
  sim.contacts = test::make_law("jiang_bond", "{kn: 1.0e7, ks: 4.0e6, width_factor: 3, tensile_strength: 1 GPa, compressive_strength: 10 GPa, shear_strength: 1 GPa}", 0.01);
  sim.scene.thickness = 0.01;
  Particles& p = sim.scene.particles;
  const double r = 1e-3;
  p.add(Vec2(0, 0), r);
  p.add(Vec2(2 * r, 0), r);
  assign_masses(p, Material{2700, MassModel::disc}, 0.01);
  sim.prepare();
  sim.begin_phase();
  const double m = p.mass[0], inertia = p.inertia[0];
  const double translational = std::sqrt(m / 1.0e7);
  const double rotational = std::sqrt(inertia / (4.0e6 * r * r + 1.0e7 * 9 * r * r / 12));
  REQUIRE(rotational < translational);
  CHECK(sim.contacts->critical_timestep(sim.scene) == Approx(rotational).epsilon(1e-12));
}

TEST_CASE("hard cases: extreme confinement warns that overlaps exceed 10 % of a radius", "[hard]") {
  const std::string out = test::temp_dir("hard_confinement");
  // Soft contacts squeezed 12 % between platens, the side walls held: overlaps of about a tenth of a radius.
  auto r = test::run_cli("run " + lattice + " --quiet --out " + out + " --set contact_law.modulus=20MPa" +
                         " --set phases.0.stop.axial_strain=0.12");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(test::read_text(out + "/log.txt"), Catch::Contains("contact overlaps reach"));
}

TEST_CASE("hard cases: a bond avalanche (every bond breaks at once) runs through and records every break", "[hard]") {
  const std::string out = test::temp_dir("hard_avalanche");
  auto r = test::run_cli("run " + lattice + " --quiet --out " + out +
                         " --set 'contact_law={name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 kPa, compressive_strength: 10 kPa, shear_strength: 1 kPa}'" +
                         " --set 'phases.0.modifiers=[{kind: bond_installer, gap: 1.0e-9 m}]'");
  INFO(r.output);
  REQUIRE(r.status == 0);
  test::Series s = test::read_series(out + "/series.csv");
  const double intact = s.num(s.rows.size() - 1, "bonds_intact[-]"), broken = s.num(s.rows.size() - 1, "bonds_broken[-]");
  CHECK(broken > 1000);
  CHECK(intact < 0.01 * broken);
  const std::string events = test::read_text(out + "/events.csv");
  CHECK(double(std::count(events.begin(), events.end(), '\n') - 1) == broken);
}

TEST_CASE("hard cases: a high-velocity impact (2 × 20 m/s head on) at the automatic time step keeps its restitution of 1 to 1 %", "[hard]") {
  Simulation sim;
  sim.contacts = test::make_law("linear", "{modulus: 10 GPa, ks: 0, friction: 0}", 1.0);
  Particles& p = sim.scene.particles;
  const double r = 1e-3;
  p.add(Vec2(-r - 1e-5, 0), r);
  p.add(Vec2(r + 1e-5, 0), r);
  assign_masses(p, Material{2650, MassModel::disc}, 1.0);
  p.vel[0] = Vec2(20, 0);
  p.vel[1] = Vec2(-20, 0);
  sim.scene.local_damping = 0;
  sim.dt_safety = 0.8;
  sim.prepare();
  sim.begin_phase();
  double max_overlap = 0;
  bool started = false;
  for (int n = 0; n < 100000; ++n) {
    sim.step({});
    const double gap = (p.pos[1] - p.pos[0]).norm() - 2 * r;
    max_overlap = std::max(max_overlap, -gap);
    started = started || gap < 0;
    if (started && gap > 1e-5) break;
  }
  REQUIRE(started);
  CHECK(max_overlap / r == Approx(0.025).epsilon(0.2));
  // The speed after over the speed before: 1 for an undamped linear spring. The contact lasts π·√(m/2k), three
  // automatic steps: the integrator's error at that resolution is the 1 % allowed.
  CHECK((p.vel[1].x() - p.vel[0].x()) / 40.0 == Approx(1.0).epsilon(0.01));
}

TEST_CASE("hard cases: a specimen builder that goes unstable is named as the cause, with what to change", "[hard]") {
  auto r = test::run_cli("run " + std::string(ROCKDEM_TESTS_DIR) + "/hard_cases/loads_unstable_specimen.yaml --quiet --out " +
                         test::temp_dir("hard_builder"));
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Catch::Contains("building the specimen with"));
  CHECK_THAT(r.output, Catch::Contains("unstable_specimen.yaml failed"));
  CHECK_THAT(r.output, Catch::Contains("unstable"));
  CHECK_THAT(r.output, Catch::Contains("Change the specimen scenario"));
}

TEST_CASE("hard cases: discs that leave the box are frozen where they left and counted, or stop the run", "[hard]") {
  // Two discs between platens (the box: the platens' extent, grown by the margin); one is shot sideways at
  // 5 m/s, past the platens' end and out of the box within the phase.
  const std::string dir = test::temp_dir("hard_escape");
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/discs.csv", "x,y,r,vx,vy,omega\n0,0,0.001,0,0,0\n0.005,0,0.001,5,0,0\n");
  test::write_text(dir + "/escape.yaml", R"(name: escape
seed: 1
material: {density: 2700 kg/m^3}
contact_law: {name: linear, kn: 1.0e9}
integration: {local_damping: 0}
specimen: {packer: from_file, file: discs.csv, walls: platens, y_min: -2 mm, y_max: 2 mm}
phases: [{name: fly, escape_margin: 5 mm, stop: {time: 3 ms}}]
)");
  auto frozen = test::run_cli("run " + dir + "/escape.yaml --quiet --out " + dir + "/freeze");
  INFO(frozen.output);
  REQUIRE(frozen.status == 0);
  const std::string log = test::read_text(dir + "/freeze/log.txt");
  CHECK_THAT(log, Catch::Contains("1 disc left the box") && Catch::Contains("frozen where they left it") &&
                      Catch::Contains("1 discs frozen outside the box"));
  const Scene scene = test::load_saved_scene(dir + "/freeze/run.h5");
  const auto& p = scene.particles;
  // The box's right edge: the discs span −1 to 6 mm (7 mm), the platens end 0.2 × 7 mm = 1.4 mm beyond at
  // 7.4 mm, and the margin adds 5 mm: 12.4 mm. The disc is frozen at the first check past it.
  CHECK(p.pos[1].x() > 0.0124);
  CHECK(p.pos[1].x() < 0.0124 + 256 * scene.dt * 5 + 1e-9);
  CHECK(p.vel[1].norm() == 0);
  CHECK(p.pos[0].x() == 0);  // the other disc untouched
  auto stopped = test::run_cli("run " + dir + "/escape.yaml --quiet --set phases.0.escape=stop --out " + dir + "/stop");
  CHECK(stopped.status == 1);
  CHECK_THAT(stopped.output, Catch::Contains("1 disc left the box") && Catch::Contains("escape: freeze"));
  auto ignored = test::run_cli("run " + dir + "/escape.yaml --quiet --set phases.0.escape=ignore --out " + dir + "/ignore");
  CHECK(ignored.status == 0);
  CHECK_THAT(test::read_text(dir + "/ignore/log.txt"), !Catch::Contains("left the box"));
}
