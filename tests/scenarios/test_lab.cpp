// The lab-test building blocks on small Lac du Bonnet specimens (about 470 discs: the LdB scenarios with
// r_min 0.8 mm): grips, the membrane, the Brazilian disc, law files and the specimen cache.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <regex>
#include <sched.h>
#include <numbers>

#include "framework/hdf5_file.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

const std::string ldb = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/ldb/";
const std::string small = " --set vars.r_min=0.8mm --set vars.r_max=1.328mm --quiet";

// All runs of this process share one specimen cache (the test process's own, tests/main.cpp).
std::string run_dir(const std::string& name) {
  static const std::string root = test::temp_dir("lab");
  return root + "/" + name;
}

YAML::Node run_test(const std::string& scenario, const std::string& name, const std::string& extra = "") {
  const std::string out = run_dir(name);
  auto r = test::run_cli("run " + ldb + scenario + small + extra + " --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  return YAML::LoadFile(out + "/report.json");
}

}  // namespace

TEST_CASE("grip: the modulus in direct tension equals the modulus in compression of the same specimen", "[e2e][lab]") {
  // jiang_bond's bonds are the same linear springs in tension and compression, so before any break the two tests
  // measure one elastic body: this checks the grips' stress (force over width) and strain (the free length
  // between the bands) against the platens'. Strong bonds keep the elastic window free of breaks: a check of the
  // boundaries, not a rock, so the set is run outside its physical bounds (admissible: false); every pair is
  // bonded, or the unbonded ones would carry compression only.
  const std::string strong = " --set contact_law.tensile_strength=500MPa --set contact_law.shear_strength=2GPa"
                             " --set contact_law.admissible=false --set contact_law.unbonded_fraction=0";
  const YAML::Node c = run_test("uniaxial.yaml", "grip_compression", strong);
  const YAML::Node t = run_test("tension.yaml", "grip_tension", strong);
  CHECK(t["test"].as<std::string>() == "direct_tension");
  const double ec = c["young_modulus"].as<double>(), et = t["young_modulus"].as<double>();
  INFO("E compression " << ec << ", E tension " << et);
  CHECK(std::abs(et / ec - 1) < 0.05);
  CHECK(t["tensile_strength"].as<double>() > 0);
  CHECK(t["tensile_strength"].as<double>() < c["ucs"].as<double>());
  CHECK(c["specimen_hash"].as<std::string>() == t["specimen_hash"].as<std::string>());
}

TEST_CASE("membrane: the boundary chain's pressure is the stress inside the specimen", "[e2e][lab]") {
  // Only the confinement: the membrane holds 10 MPa on the free sides, servo platens 10 MPa on the ends.
  auto contact_stress = [](const std::string& name, const std::string& size) {
    const std::string out = run_dir(name);
    auto r = test::run_cli("run " + ldb + "biaxial_membrane.yaml" + size + " --quiet --set \"phases.2.stop={steps: 1}\" --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    test::Series s = test::read_series(out + "/series.csv");
    size_t last = 0;
    for (size_t k = 0; k < s.rows.size(); ++k)
      if (s.rows[k][0] == "confine") last = k;
    REQUIRE(last > 0);
    CHECK(std::abs(s.num(last, "lateral_stress[Pa]") - 10e6) < 1);
    CHECK(std::abs(s.num(last, "syy_contacts[Pa]") / 10e6 - 1) < 0.03);
    return s.num(last, "sxx_contacts[Pa]") / 10e6;
  };
  const double coarse = contact_stress("membrane_coarse", " --set vars.r_min=0.8mm --set vars.r_max=1.328mm");
  const double fine = contact_stress("membrane_fine", " --set vars.r_min=0.4mm --set vars.r_max=0.664mm");
  INFO("contact stress xx / σ3: r_min 0.8 mm " << coarse << ", r_min 0.4 mm " << fine);
  // Across any vertical section the chain's forces add up to σ3·H·t exactly (the force balance of the part on
  // one side). The contact stress is a volume average: the chain pushes at the discs' centres, the area reaches
  // to their edges, and platen friction takes a share, so it reads lower — less so for finer discs.
  CHECK(coarse > 0.82);
  CHECK(coarse < 1.0);
  CHECK(fine < 1.0);
  CHECK(fine > coarse);
}

TEST_CASE("brazilian: the report's strength is 2P/(πDt) of the recorded peak load on the carved disc", "[e2e][lab]") {
  const YAML::Node b = run_test("brazilian.yaml", "brazilian");
  const double p = b["peak_load"].as<double>(), d = b["diameter"].as<double>();
  CHECK(b["tensile_strength"].as<double>() == Approx(2 * p / (std::numbers::pi * d * 1.0)).epsilon(1e-9));
  // The disc is the one inscribed in the 31.7 mm square (walls pushed a little wider by packing), less the
  // discs that straddle its edge.
  CHECK(d > 0.028);
  CHECK(d < 0.0335);
  CHECK(b["particles"].as<int>() < 0.85 * 470);
  // jiang_bond's disc splits along the loaded diameter, as a valid lab test does.
  CHECK(b["split_through_centre"].as<bool>());
  CHECK(b["central_breaks"].as<int>() > 0);
}

TEST_CASE("jaws: the ISRM's curved jaws load the disc through their arc, 2P/(πDt) as with platens, deterministic", "[e2e][lab]") {
  const YAML::Node flat = run_test("brazilian.yaml", "jaws_flat");
  const YAML::Node jaws = run_test("brazilian_jaws.yaml", "jaws");
  const double p = jaws["peak_load"].as<double>(), d = jaws["diameter"].as<double>();
  CHECK(p > 0);
  CHECK(jaws["tensile_strength"].as<double>() == Approx(2 * p / (std::numbers::pi * d * 1.0)).epsilon(1e-9));
  CHECK(jaws["specimen_hash"].as<std::string>() == flat["specimen_hash"].as<std::string>());
  // What bears the load at the peak. A jaw does not spread it over more discs than a flat platen here: the
  // carved disc's rim is rough on the scale of a disc, far beyond the jaw's closeness to the circle, and both
  // bear on the one or two discs that stick out (scenarios/ldb/measured/brazilian_jaws.md). The jaw's must lie
  // on its arc, well inside its ends (46° from the axis).
  const auto degrees = [](const YAML::Node& r, const char* key) { return r[key].as<double>() * 180 / std::numbers::pi; };
  const double on_jaw = jaws["platen_contacts_at_peak"].as<double>(), on_platen = flat["platen_contacts_at_peak"].as<double>();
  const double arc = degrees(jaws, "platen_contact_arc_at_peak"), offset = degrees(jaws, "platen_contact_offset_at_peak");
  INFO("contacts at the peak: jaw " << on_jaw << ", flat platen " << on_platen << "; the jaw's arc " << arc << "°, " << offset
                                    << "° off the axis; the platen's " << degrees(flat, "platen_contact_offset_at_peak") << "° off");
  CHECK(on_jaw >= 1);
  CHECK(on_platen >= 1);
  CHECK(offset + 0.5 * arc < 40);
  // The jaws are arcs of 1.5 × the disc's radius in the saved state (the radius that reaches the farthest rim
  // from the centre of the discs' extent, which strains of 1e-3 barely change); seat and load moved them as walls.
  const Scene s = test::load_saved_scene(run_dir("jaws") + "/run.h5");
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (size_t i = 0; i < s.particles.size(); ++i)
    lo = lo.cwiseMin(Vec2(s.particles.pos[i].array() - s.particles.radius[i])), hi = hi.cwiseMax(Vec2(s.particles.pos[i].array() + s.particles.radius[i]));
  double radius = 0;
  for (size_t i = 0; i < s.particles.size(); ++i) radius = std::max(radius, (s.particles.pos[i] - 0.5 * (lo + hi)).norm() + s.particles.radius[i]);
  const Wall& top = s.walls[s.wall_index("top")];
  CHECK(top.arc_radius == Approx(1.5 * radius).epsilon(0.01));
  CHECK(s.walls[s.wall_index("bottom")].arc_radius == top.arc_radius);
  CHECK(jaws["peak_strain"].as<double>() > 0);
  // The same run again, on two threads and with xdmf frames: the same curve, bit for bit, and each jaw drawn as
  // 32 segments on its arc. (This disc has fewer than 1,024 pairs, so only the integration is split; the
  // threaded contact pass is checked by the determinism and law tests.)
  const std::string frames = " --set 'recorders=[{kind: series, every: 200}, {kind: report, phase: load, test: brazilian, every: 20},"
                             " {kind: xdmf, every: 100000}]'";
  const YAML::Node again = run_test("brazilian_jaws.yaml", "jaws_again", " --threads 2" + frames);
  CHECK(again["peak_load"].as<double>() == p);
  CHECK(test::read_text(run_dir("jaws_again") + "/curve.csv") == test::read_text(run_dir("jaws") + "/curve.csv"));
  std::string last;
  for (const auto& e : std::filesystem::directory_iterator(run_dir("jaws_again") + "/xdmf"))
    if (e.path().extension() == ".h5") last = std::max(last, e.path().string());
  REQUIRE(!last.empty());
  H5File h(last, false);
  const std::vector<double> points = h.read<double>("walls/points");
  const std::vector<uint32_t> wall = h.read<uint32_t>("walls/wall");
  REQUIRE(wall.size() == 64);
  REQUIRE(points.size() == 4 * wall.size());
  const Wall& jaw = s.walls[wall[0]];
  const Vec2 centre = arc_circle(jaw).centre;
  for (size_t k = 0; k < 32; ++k) CHECK((Vec2(points[2 * k], points[2 * k + 1]) - centre).norm() == Approx(jaw.arc_radius));
}

TEST_CASE("specimen cache: a specimen scenario is built once, reused, and gives every law the same start", "[e2e][lab]") {
  const YAML::Node first = run_test("uniaxial.yaml", "cache_first", " --set law=parallel_bond");
  const YAML::Node again = run_test("uniaxial.yaml", "cache_again");
  CHECK(first["law"].as<std::string>() == "parallel_bond");
  CHECK(again["law"].as<std::string>() == "jiang_bond");
  CHECK(first["specimen_hash"].as<std::string>() == again["specimen_hash"].as<std::string>());
  CHECK_THAT(test::read_text(run_dir("cache_again") + "/log.txt"), Catch::Contains("reusing the specimen"));
}

TEST_CASE("law files: `law: NAME` supplies contact_law, keys set in the scenario win, errors name the law file", "[config][lab]") {
  const std::string dir = test::temp_dir("law_files");
  std::filesystem::create_directories(dir + "/laws");
  std::ofstream(dir + "/laws/soft.yaml") << "contact_law: {name: linear, modulus: 1 GPa, friction: 0.3}\n";
  std::ofstream(dir + "/laws/broken.yaml") << "contact_law:\n  name: linear\n  friction: 0.3\n  modulus: lots\n";
  std::ofstream(dir + "/test.yaml") << "law: soft\nseed: 1\ncontact_law: {friction: 0.1}\n"
                                       "specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}\n"
                                       "phases:\n  - {name: settle, stop: {steps: 10}}\n";
  auto ok = test::run_cli("run " + dir + "/test.yaml --quiet --out " + dir + "/run");
  INFO(ok.output);
  REQUIRE(ok.status == 0);
  const YAML::Node resolved = YAML::LoadFile(dir + "/run/config.resolved.yaml");
  CHECK(resolved["contact_law"]["modulus"].as<std::string>() == "1 GPa");
  CHECK(resolved["contact_law"]["friction"].as<double>() == 0.1);
  auto bad = test::run_cli("check " + dir + "/test.yaml --set law=broken");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::StartsWith(dir + "/laws/broken.yaml:4:") && Catch::Contains("contact_law.modulus"));
  auto missing = test::run_cli("check " + dir + "/test.yaml --set law=nothing");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Catch::Contains("--set law=nothing") && Catch::Contains("expected one of: broken, jiang_bond,") && Catch::Contains(", soft"));
}

TEST_CASE("vars: a value named once and varied with --set", "[config][lab]") {
  auto r = test::run_cli("check " + ldb + "biaxial.yaml --set vars.confining=7MPa");
  CHECK(r.status == 0);
  const std::string dir = test::temp_dir("vars");
  auto run = test::run_cli("run " + ldb + "biaxial.yaml" + small + " --set vars.confining=7MPa --set \"phases.2.stop={steps: 1}\" --out " + dir + "/run");
  INFO(run.output);
  REQUIRE(run.status == 0);
  const YAML::Node resolved = YAML::LoadFile(dir + "/run/config.resolved.yaml");
  CHECK(resolved["phases"][1]["controllers"][0]["stress"].as<std::string>() == "7MPa");
  CHECK(resolved["phases"][2]["controllers"][0]["stress"].as<std::string>() == "7MPa");
}

TEST_CASE("vars: a --set of a var the scenario does not have is an error, in a suite one that no test has", "[config][lab]") {
  auto typo = test::run_cli("check " + ldb + "biaxial.yaml --set vars.confinig=7MPa");
  CHECK(typo.status == 2);
  CHECK_THAT(typo.output, Catch::StartsWith(ldb + "biaxial.yaml: --set vars.confinig=7MPa: the scenario has no var 'confinig', expected one of: ") &&
                              Catch::Contains("confining"));
  // The suite's uniaxial and Brazilian tests have no confining stress: the var goes to the biaxial tests alone.
  CHECK(test::run_cli("check " + ldb + "suite.yaml --set vars.confining=7MPa").status == 0);
  auto none = test::run_cli("check " + ldb + "suite.yaml --set vars.confinig=7MPa");
  CHECK(none.status == 2);
  CHECK_THAT(none.output, Catch::StartsWith(ldb + "suite.yaml: --set vars.confinig=7MPa: no test of the suite has a var 'confinig', expected one of: ") &&
                             Catch::Contains("confining"));
  // A scenario without vars, and a whole vars block replaced by one --set: what a later --set may set is the new block's.
  const std::string bench = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/bench/granular_10k.yaml";
  auto bare = test::run_cli("check " + bench + " --set vars.x=1");
  CHECK(bare.status == 2);
  CHECK_THAT(bare.output, Catch::Contains("--set vars.x=1: the scenario has no var 'x' (it has no vars)"));
  CHECK(test::run_cli("check " + bench + " --set \"vars={x: 1}\" --set vars.x=2").status == 0);
  auto replaced = test::run_cli("check " + ldb + "biaxial.yaml --set \"vars={x: 1}\" --set vars.confining=3MPa");
  CHECK(replaced.status == 2);
  CHECK_THAT(replaced.output, Catch::Contains("the scenario has no var 'confining', expected one of: x"));
  // The same two given to a suite: each test gets the block, and then the var the block has.
  auto suite_block = test::run_cli("check " + ldb + "suite.yaml --set \"vars={x: 1}\" --set vars.x=2");
  CHECK_THAT(suite_block.output, !Catch::Contains("no test of the suite has a var"));
}

TEST_CASE("threads: more threads than cores is a warning, the run goes on", "[config][lab]") {
  cpu_set_t allowed;
  REQUIRE(sched_getaffinity(0, sizeof allowed, &allowed) == 0);
  const int cores = CPU_COUNT(&allowed);
  const std::string dir = test::temp_dir("threads");
  const std::string steps = " --set \"phases=[{name: load, stop: {steps: 10}}]\" --out ";
  auto over = test::run_cli("run " + ldb + "uniaxial.yaml" + small + " --threads " + std::to_string(cores + 1) + steps + dir + "/over");
  INFO(over.output);
  CHECK(over.status == 0);
  CHECK_THAT(over.output, Catch::Contains("warning: " + std::to_string(cores + 1) + " threads on " + std::to_string(cores) + " core"));
  auto fits = test::run_cli("run " + ldb + "uniaxial.yaml" + small + " --threads " + std::to_string(cores) + steps + dir + "/fits");
  CHECK(fits.status == 0);
  CHECK_THAT(fits.output, !Catch::Contains("warning:"));
  // One-thread runs beyond the cores share them without a barrier: no warning.
  auto single = test::run_cli("run " + ldb + "uniaxial.yaml" + small + " --threads 1 --jobs " + std::to_string(cores + 1) + steps + dir + "/single");
  CHECK(single.status == 0);
  CHECK_THAT(single.output, !Catch::Contains("warning:"));
}

TEST_CASE("report: a bonded uniaxial test reports ordered marked stresses, its breaks and its pictures", "[e2e][bonds][report]") {
  const YAML::Node rep = run_test("uniaxial.yaml", "report");
  const std::string out = run_dir("report");
  const double E = rep["young_modulus"].as<double>(), ucs = rep["ucs"].as<double>();
  const double ci = rep["sigma_ci"].as<double>(), cd = rep["sigma_cd"].as<double>(), cc = rep["sigma_cc"].as<double>();
  INFO("E " << E << ", UCS " << ucs << ", cc " << cc << ", ci " << ci << ", cd " << cd);
  CHECK(cc <= ci);
  CHECK(ci <= cd);
  CHECK(cd <= ucs);
  CHECK(rep["law"].as<std::string>() == "jiang_bond");
  CHECK(rep["specimen_hash"].as<std::string>().size() == 16);
  // Quasi-static: the two platens carry the same stress at the peak.
  CHECK(std::abs(rep["platen_stress_ratio_at_peak"].as<double>() - 1) < 0.02);
  int broken = 0;
  for (const char* mode : {"tension", "shear", "rolling", "compression", "combined"}) broken += rep["bonds_broken"][mode].as<int>();
  CHECK(broken > 10);
  REQUIRE(rep["stages"].size() == 5);
  for (size_t k = 1; k < 5; ++k) CHECK(rep["stages"][k]["stress_from"].as<double>() == rep["stages"][k - 1]["stress_to"].as<double>());
  for (const char* f : {"report.md", "report.svg", "curve.csv", "events.csv", "crack_map.svg"}) CHECK(std::filesystem::exists(out + "/" + f));
  // Every figure of report.md to four significant digits: nothing like "114.487834 MPa".
  const std::string md = test::read_text(out + "/report.md");
  std::smatch long_number;
  const bool found = std::regex_search(md, long_number, std::regex("[1-9][0-9]*\\.[0-9]{4,}"));
  INFO("in report.md: " << long_number.str());
  CHECK_FALSE(found);
  // A bonded specimen's closure stage has zero width, and the report says why.
  CHECK_THAT(md, Catch::Contains("Crack closure has zero width"));
  // The crack map draws one crack per event.
  const std::string map = test::read_text(out + "/crack_map.svg");
  size_t lines = 0;
  for (size_t at = map.find("<line"); at != std::string::npos; at = map.find("<line", at + 1)) ++lines;
  CHECK(lines == size_t(broken));
}

TEST_CASE("resume: a lab test killed while loading resumes to the same report", "[e2e][restart][lab]") {
  const YAML::Node whole = run_test("uniaxial.yaml", "resume_reference");
  const std::string out = run_dir("resume_killed");
  auto r = test::kill_in_phase_then_resume("run " + ldb + "uniaxial.yaml" + small + " --set checkpoint.every=1000", out, 1);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(test::read_text(out + "/curve.csv") == test::read_text(run_dir("resume_reference") + "/curve.csv"));
  CHECK(test::read_text(out + "/report.json") == test::read_text(run_dir("resume_reference") + "/report.json"));
  CHECK(test::read_text(out + "/events.csv") == test::read_text(run_dir("resume_reference") + "/events.csv"));
}

namespace {

// Regression bands of the calibrated laws on the small specimen (r_min 0.8 mm): the figures these tests
// measured when the calibration was committed, with a tolerance for what may move them a little (a change of
// the packing, of the summation order). A change of physics moves them more and fails here.
struct Band {
  const char* key;
  double value, tolerance;  // relative, or absolute for the friction angle
};

// Measured with the shipped law files on this specimen, built by the genesis sequence of specimen.yaml
// (installation at 0.1 MPa, floater elimination). A different seed moves UCS by about 14 % (five seeds of the
// main job: 160–228 MPa), so the bands are about that wide; a change of physics moves them further. The genesis
// change moved them (from the specimen settled at 1 MPa with its floaters, r_min 0.8 mm): jiang_bond E 52.0 →
// 61.2 GPa, UCS 193 → 226 MPa, direct tension 9.85 → 8.96 MPa, Brazilian 29.5 → 22.6 MPa, φ 56.2 → 57.5°;
// parallel_bond E 67.8 → 74.8 GPa, ν 0.250 → 0.243, UCS 215 → 215 MPa, direct tension 61.8 → 68.1 MPa,
// Brazilian 38.3 → 28.1 MPa, φ 30.8 → 40.9°. The admissible jiang_bond set (laws/jiang_bond.yaml, from
// calibrate_jiang_admissible.yaml) replaced the earlier one: E 74.3 GPa, UCS 113 MPa, direct tension 7.22 MPa,
// Brazilian 19.6 MPa, φ 58.7° on this specimen (rockdem compare suite.yaml --laws jiang_bond,parallel_bond
// --set vars.r_min=0.8mm --set vars.r_max=1.328mm). The suite's Brazilian test moved to the disc packed
// against its circle, loaded through curved jaws (brazilian_circle_jaws.yaml): on the axis, not off it as the
// carved disc was, jiang_bond 19.6 → 25.1 MPa and parallel_bond 28.1 → 58.4 MPa.
const std::vector<Band> JIANG_BANDS = {{"young_modulus", 74.3e9, 0.20},      {"ucs", 113e6, 0.20},
                                       {"direct_tensile_strength", 7.22e6, 0.30}, {"brazilian_strength", 25.1e6, 0.30},
                                       {"friction_angle", 58.7, 6.0}};
const std::vector<Band> PB_BANDS = {{"young_modulus", 74.8e9, 0.15},       {"poisson_ratio", 0.243, 0.15}, {"ucs", 215e6, 0.20},
                                    {"direct_tensile_strength", 68.1e6, 0.20}, {"brazilian_strength", 58.4e6, 0.30},
                                    {"friction_angle", 40.9, 6.0}};

void check_bands(const YAML::Node& props, const std::vector<Band>& bands, const std::string& law) {
  for (const Band& b : bands) {
    INFO(law << ": " << b.key);
    REQUIRE(props[b.key]);
    const double v = props[b.key].as<double>();
    const double tol = std::string(b.key) == "friction_angle" ? b.tolerance : b.tolerance * std::abs(b.value);
    INFO("measured " << v << ", band " << b.value << " ± " << tol);
    CHECK(std::abs(v - b.value) <= tol);
  }
}

}  // namespace

TEST_CASE("compare: the Lac du Bonnet suite with both laws on the identical specimen, figures in their bands", "[e2e][lab][slow]") {
  const std::string out = run_dir("compare_suite");
  auto r = test::run_cli("compare " + ldb + "suite.yaml --laws jiang_bond,parallel_bond" + small + " --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node cmp = YAML::LoadFile(out + "/compare.json");
  CHECK(cmp["identical_specimens"].as<bool>());
  for (const char* law : {"jiang_bond", "parallel_bond"})
    for (const char* test : {"uniaxial", "biaxial_5MPa", "biaxial_10MPa", "biaxial_20MPa", "direct_tension", "brazilian"}) {
      INFO(law << " " << test);
      const YAML::Node rep = YAML::LoadFile(out + "/" + law + "/" + test + "/report.json");
      CHECK(rep["law"].as<std::string>() == law);
      CHECK(std::filesystem::exists(out + "/" + law + "/" + test + "/crack_map.svg"));
    }
  const std::string md = test::read_text(out + "/compare.md");
  CHECK_THAT(md, Catch::Contains("| jiang_bond |") && Catch::Contains("parallel_bond / lab"));
  for (const char* f : {"compare.svg", "cracks.svg"}) CHECK(std::filesystem::exists(out + "/" + f));
  check_bands(cmp["laws"]["jiang_bond"]["properties"], JIANG_BANDS, "jiang_bond");
  check_bands(cmp["laws"]["parallel_bond"]["properties"], PB_BANDS, "parallel_bond");
  // What the normal-force-dependent bond is for: a steeper strength envelope and a much larger ratio of
  // compressive to direct tensile strength than the parallel bond calibrated to the same E and UCS.
  const YAML::Node jb = cmp["laws"]["jiang_bond"]["properties"], pb = cmp["laws"]["parallel_bond"]["properties"];
  CHECK(jb["friction_angle"].as<double>() > pb["friction_angle"].as<double>() + 15);
  CHECK(jb["ucs_to_direct_tensile_ratio"].as<double>() > 3 * pb["ucs_to_direct_tensile_ratio"].as<double>());
}

TEST_CASE("suite: two tests at once in their own processes give the same reports as one at a time", "[e2e][lab]") {
  const std::string one = run_dir("suite_jobs1"), two = run_dir("suite_jobs2");
  auto a = test::run_cli("run " + ldb + "suite.yaml" + small + " --out " + one);
  auto b = test::run_cli("run " + ldb + "suite.yaml" + small + " --jobs 2 --out " + two);
  INFO(a.output << b.output);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
  for (const char* t : {"uniaxial", "biaxial_5MPa", "biaxial_10MPa", "biaxial_20MPa", "direct_tension", "brazilian"}) {
    INFO(t);
    CHECK(test::read_text(one + "/" + t + "/report.json") == test::read_text(two + "/" + t + "/report.json"));
  }
  const YAML::Node s1 = YAML::LoadFile(one + "/suite.json"), s2 = YAML::LoadFile(two + "/suite.json");
  CHECK(s1["properties"]["friction_angle"].as<double>() == s2["properties"]["friction_angle"].as<double>());
  CHECK_THAT(test::read_text(two + "/suite.md"), Catch::Contains("| friction angle φ [°] |"));
  // The suite's report.json has a test report's keys where they apply to the suite.
  const YAML::Node rep = YAML::LoadFile(two + "/report.json");
  for (const char* key : {"law", "specimen_hash", "young_modulus", "ucs", "tensile_strength", "friction_angle", "cohesion", "ucs_to_tensile_ratio"})
    CHECK(rep[key]);
  CHECK(rep["friction_angle"].as<double>() == s2["properties"]["friction_angle"].as<double>());
}

TEST_CASE("membrane: a biaxial test with the flexible boundary, both laws, confinement strengthens", "[e2e][lab]") {
  for (const char* law : {"jiang_bond", "parallel_bond"}) {
    INFO(law);
    const std::string set = std::string(" --set law=") + law;
    const YAML::Node confined = run_test("biaxial_membrane.yaml", std::string("membrane_biaxial_") + law, set);
    const YAML::Node free = run_test("uniaxial.yaml", std::string("membrane_uniaxial_") + law, set);
    CHECK(confined["confining_stress"].as<double>() == Approx(10e6).epsilon(1e-9));
    CHECK_FALSE(confined["ucs"]);  // confined: a peak stress, not a UCS
    CHECK(confined["peak_stress"].as<double>() > free["ucs"].as<double>() + 10e6);
    CHECK(confined["young_modulus"].as<double>() == Approx(free["young_modulus"].as<double>()).epsilon(0.25));
  }
}

TEST_CASE("compare: a single biaxial test tables every figure of its report, law beside law", "[e2e][lab]") {
  const std::string out = run_dir("compare_biaxial");
  auto r = test::run_cli("compare " + ldb + "biaxial.yaml --laws jiang_bond,parallel_bond" + small + " --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node j = YAML::LoadFile(out + "/compare.json");
  for (const char* law : {"jiang_bond", "parallel_bond"}) {
    const YAML::Node f = j["laws"][law]["figures"];
    const YAML::Node rep = YAML::LoadFile(out + "/" + law + "/biaxial/report.json");
    // Each figure is the test's own, not just E.
    for (const char* k : {"peak_stress", "poisson_ratio", "sigma_ci", "sigma_cd", "axial_strain_at_peak", "lateral_strain_at_peak", "macro_cracks"}) {
      INFO(law << " " << k);
      REQUIRE(f[k].IsScalar());
      CHECK(f[k].as<double>() == rep[k].as<double>());
    }
    CHECK(f["bonds_broken.shear"].as<double>() == rep["bonds_broken"]["shear"].as<double>());
  }
  CHECK_THAT(test::read_text(out + "/compare.md"), Catch::Contains("| `sigma_cd` |"));
  // The picture overlays the lateral and volumetric curves of both laws beside the axial ones.
  const std::string svg = test::read_text(out + "/compare.svg");
  // Well-formed enough for a browser: no text that opens a tag (a label "lateral < 0" once did).
  CHECK_FALSE(std::regex_search(svg, std::regex("<[^a-zA-Z/?!]")));
  CHECK_THAT(svg, Catch::Contains("biaxial: lateral and volumetric") && Catch::Contains(">jiang_bond lateral<") &&
                      Catch::Contains(">parallel_bond volumetric (dashed)<"));
}
