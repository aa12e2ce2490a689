// What a verification scenario needs to say: clamped discs, applied forces and moments against the parallel
// bond's closed forms (tests/laws/pb_*.yaml give the same bond), an `equilibrium` stop a clamp does not
// defeat, and initial velocities read from a particle file.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "support.hpp"

using namespace rockdem;

namespace {

// Two discs of radius 1 mm, 0.2 µm apart so that only the bond acts (the linear contact never touches), in a
// 10 mm thick slice. Parallel bond: k̄n = Ē/L = 1e13 Pa/m, k̄s = k̄n/2.5, R̄ = 1 mm, Ā = 2R̄t = 2e-5 m²,
// Ī = (2/3)R̄³t = 6.667e-12 m⁴.
const char* two_discs = "x y r\n0 0 0.001\n0.0020002 0 0.001\n";
const double kn_bar = 20e9 / 2e-3, ks_bar = kn_bar / 2.5, area = 2e-5, inertia = 2.0 / 3.0 * 1e-9 * 1e-2, r = 1e-3;

std::string bonded_pair(const std::string& controllers, const std::string& stop = "{equilibrium: 1.0e-6, steps: 400000}") {
  return R"(name: pair
seed: 1
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
integration: {local_damping: 0.7}
specimen: {packer: from_file, file: discs.txt, walls: none}
phases:
  - name: load
    modifiers:
      - {kind: bond_installer, gap: 1 um}
      - {kind: group, name: root, x_min: -0.5 mm, x_max: 0.5 mm, y_min: -0.5 mm, y_max: 0.5 mm}
      - {kind: group, name: tip, x_min: 1.5 mm, x_max: 2.5 mm, y_min: -0.5 mm, y_max: 0.5 mm}
    controllers: )" + controllers + R"(
    stop: )" + stop + "\n";
}

struct Ended {
  Scene scene;
  std::string log;
};

Ended run_pair(const std::string& name, const std::string& controllers, const std::string& stop = "{equilibrium: 1.0e-6, steps: 400000}") {
  const std::string dir = test::temp_dir(name);
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/discs.txt", two_discs);
  test::write_text(dir + "/pair.yaml", bonded_pair(controllers, stop));
  auto r = test::run_cli("run " + dir + "/pair.yaml --quiet --out " + dir + "/run");
  INFO(r.output);
  REQUIRE(r.status == 0);
  return {test::load_saved_scene(dir + "/run/run.h5"), test::read_text(dir + "/run/log.txt")};
}

}  // namespace

TEST_CASE("applied_load: a force on a bonded disc held at the other end stretches the bond by F/(k̄n·Ā)", "[e2e][loads]") {
  const double force = 100;  // a bond stress of 5 MPa, half its strength
  Ended e = run_pair("load_tension", "[{kind: clamp, group: root}, {kind: applied_load, group: tip, force_x: 100 N, ramp: 0.1 ms}]");
  const auto& p = e.scene.particles;
  REQUIRE(p.size() == 2);
  CHECK(p.pos[0].x() == 0);  // clamped: not moved at all
  CHECK(p.pos[0].y() == 0);
  const double stretch = p.pos[1].x() - 0.0020002;
  CHECK(stretch == Approx(force / (kn_bar * area)).epsilon(0.005));
  CHECK(std::abs(p.pos[1].y()) < 1e-12);
  // The equilibrium stop ended the phase: the clamped disc's reaction is not an imbalance.
  CHECK(e.scene.step < 400000);
  CHECK_THAT(e.log, Catch::Contains("(equilibrium") && Catch::Contains("clamp root: force on the clamped discs"));
}

TEST_CASE("applied_load: a moment on a disc held in translation turns it against the bond's bending and shear stiffness", "[e2e][loads]") {
  // Turning the tip by θ bends the bond (M = k̄n·Ī·θ) and slides its contact point by r·θ against k̄s·Ā, whose
  // force acts on the lever r: M = (k̄n·Ī + k̄s·Ā·r²)·θ.
  const double moment = 0.01;
  Ended e = run_pair("load_moment", "[{kind: clamp, group: root}, {kind: clamp, group: tip, dofs: [x, y]}, {kind: applied_load, group: tip, moment: 0.01 N*m, ramp: 0.1 ms}]");
  const auto& p = e.scene.particles;
  const double lever = 0.5 * 0.0020002;  // the contact point lies midway
  CHECK(p.angle[1] == Approx(moment / (kn_bar * inertia + ks_bar * area * lever * lever)).epsilon(0.005));
  CHECK(p.angle[0] == 0);
  CHECK(p.pos[1].x() == 0.0020002);
  CHECK(e.scene.step < 400000);
}

TEST_CASE("clamp: the held component moves at the imposed velocity, exactly; the free ones are integrated", "[e2e][loads]") {
  Ended e = run_pair("clamp_velocity", "[{kind: clamp, group: root}, {kind: clamp, group: tip, dofs: [y], velocity_y: 1 mm/s}]", "{time: 0.2 ms}");
  const auto& p = e.scene.particles;
  CHECK(p.pos[1].y() == Approx(1e-3 * e.scene.time).epsilon(1e-9));
  CHECK(p.pos[0].y() == 0);
  // The bond pulls the tip back towards the root as it is carried sideways, and turns it.
  CHECK(p.pos[1].x() < 0.0020002);
  CHECK(p.angle[1] != 0);
}

TEST_CASE("from_file: velocities and spins read from the particle file's vx, vy and omega columns", "[e2e][loads]") {
  const std::string dir = test::temp_dir("file_velocities");
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/discs.csv", "x,y,r,vx,vy,omega\n0,0,1,2,-1,3\n10,0,1,0,0,0\n");
  test::write_text(dir + "/free.yaml", R"(name: free
seed: 1
material: {density: 1}
contact_law: {name: parallel_bond, kn: 1.0e5, ks: 4.0e4, friction: 0.5, bond_modulus: 1 MPa, tensile_strength: 1 MPa, shear_strength: 1 MPa}
integration: {timestep: 1.0e-3, local_damping: 0}
specimen: {packer: from_file, file: discs.csv, walls: none, velocity_unit: 1 mm/s}
phases: [{name: fly, stop: {steps: 1000}}]
)");
  auto r = test::run_cli("run " + dir + "/free.yaml --quiet --out " + dir + "/run");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const Scene scene = test::load_saved_scene(dir + "/run/run.h5");
  const auto& p = scene.particles;
  // Free flight for 1 s (no bonds, the discs apart): x = 2 mm/s · 1 s, y = −1 mm/s · 1 s; the spin, 3 rad/s,
  // is read without a unit scale and turns the disc by 3 rad.
  CHECK(p.pos[0].x() == Approx(2e-3).epsilon(1e-9));
  CHECK(p.pos[0].y() == Approx(-1e-3).epsilon(1e-9));
  CHECK(p.vel[0].x() == Approx(2e-3));
  CHECK(p.omega[0] == Approx(3));
  CHECK(p.angle[0] == Approx(3).epsilon(1e-9));
  CHECK(p.pos[1].x() == 10);
  // A column that is not a number on a data line is refused with the file's line.
  test::write_text(dir + "/discs.csv", "x,y,r,vx,vy,omega\n0,0,1,2,-1,fast\n");
  auto bad = test::run_cli("check " + dir + "/free.yaml");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("discs.csv:2:"));
}
