// FIRE phases end to end: a run killed in a FIRE phase resumes from its checkpoint to the same bytes (FIRE's α,
// its step and its counters are in the checkpoint), and two threads give what one gives.
#include <catch2/catch.hpp>

#include <filesystem>

#include "support.hpp"

using namespace rockdem;

namespace {

// 190 discs consolidated at 1 MPa, then unloaded to 0.1 MPa by FIRE.
std::string fire_scenario(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/fire.yaml";
  test::write_text(path,
                   "name: fire_resume\nseed: 1\nmaterial: {density: 2630 kg/m^3}\n"
                   "contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}\n"
                   "specimen: {packer: radius_expansion, width: 16 mm, height: 32 mm, r_min: 0.6 mm, r_max: 0.996 mm,\n"
                   "           stress: 1 MPa, minimiser: fire}\n"
                   "recorders: [{kind: series, every: 200}]\n"
                   "phases:\n"
                   "  - name: install\n"
                   "    minimiser: fire\n"
                   "    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 0.1 MPa}]\n"
                   "    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 60000}\n");
  return path;
}

}  // namespace

TEST_CASE("fire: a run killed in a FIRE phase resumes to the same bytes, and two threads give one's", "[e2e][fire][restart]") {
  const std::string dir = test::temp_dir("fire_resume");
  const std::string scenario = fire_scenario(dir);
  auto whole = test::run_cli("run " + scenario + " --quiet --out " + dir + "/whole");
  INFO(whole.output);
  REQUIRE(whole.status == 0);
  const std::string log = test::read_text(dir + "/whole/log.txt");
  CHECK_THAT(log, Catch::Contains("minimised by FIRE"));
  CHECK_THAT(log, Catch::Contains("phase install: ended after"));
  CHECK_THAT(log, Catch::Contains("(equilibrium)"));
  auto two = test::run_cli("run " + scenario + " --quiet --threads 2 --out " + dir + "/two");
  REQUIRE(two.status == 0);
  CHECK(test::read_text(dir + "/two/series.csv") == test::read_text(dir + "/whole/series.csv"));
  auto r = test::kill_in_phase_then_resume("run " + scenario + " --set checkpoint.every=1000", dir + "/killed", 0);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(test::read_text(dir + "/killed/series.csv") == test::read_text(dir + "/whole/series.csv"));
}
