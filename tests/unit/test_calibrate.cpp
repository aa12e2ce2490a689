// `rockdem calibrate`: the objective and constraint arithmetic on made-up figures, the targets' bands, and the
// calibrate file's validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "framework/cli/calibrate_parts.hpp"
#include "support.hpp"

using namespace rockdem;
using namespace rockdem::calibrate;

namespace {

Spec synthetic() {
  Spec s;
  s.algorithm = "cobyla";
  s.figures = {{"ucs", 1, 200e6, 20e6, false}, {"young_modulus", 2, 69e9, 6.9e9, false}, {"ucs_to_tensile_ratio", 1, 15, 6.5, true}};
  s.constraints = {{"sigma_cd/ucs", "sigma_cd/ucs >= 0.7", Constraint::min, 0.7},
                   {"broken_bond_fraction_at_half_peak", "broken_bond_fraction_at_half_peak <= 0.02", Constraint::max, 0.02},
                   {"admissible", "admissible == true", Constraint::equals, 1},
                   {"tangent_modulus_at_half_peak/initial_tangent_modulus", "... >= 0.85", Constraint::min, 0.85}};
  return s;
}

}  // namespace

TEST_CASE("calibrate: the objective is the weighted sum of squared misfits in bands, over seed means", "[calibrate]") {
  const Spec s = synthetic();
  // Seed means: ucs 210 MPa (half a band high), E 69 GPa ± 0 (on target), the ratio 20 (above its minimum).
  std::vector<std::map<std::string, double>> seeds = {
      {{"ucs", 200e6}, {"young_modulus", 68e9}, {"ucs_to_tensile_ratio", 18}, {"sigma_cd", 160e6}, {"broken_bond_fraction_at_half_peak", 0.01}, {"admissible", 1}},
      {{"ucs", 220e6}, {"young_modulus", 70e9}, {"ucs_to_tensile_ratio", 22}, {"sigma_cd", 143e6}, {"broken_bond_fraction_at_half_peak", 0.03}, {"admissible", 1}}};
  Evaluation e;
  score(s, seeds, e);
  CHECK(e.mean["ucs"] == Approx(210e6));
  CHECK(e.sd["ucs"] == Approx(std::sqrt(2.0) * 10e6));  // sample standard deviation (n − 1)
  CHECK(e.mean["young_modulus"] == Approx(69e9));
  // 1·(10/20)² + 2·0² + (one-sided, above its minimum) 0
  CHECK(e.objective == Approx(0.25));
  // sigma_cd/ucs per seed: 0.8 and 0.65, mean 0.725 ≥ 0.7: met, g = (0.7 − 0.725)/0.7.
  CHECK(e.mean["sigma_cd/ucs"] == Approx(0.725));
  REQUIRE(e.g.size() == 4);
  CHECK(e.g[0] == Approx((0.7 - 0.725) / 0.7));
  CHECK(e.g[1] == Approx(0.0));  // mean fraction 0.02, exactly at its maximum: binding, met
  CHECK(e.g[2] == Approx(0.0));
  CHECK(std::isnan(e.g[3]));  // no report has the tangent moduli: not measured, not a violation
  CHECK(e.feasible);

  // A seed that was not admissible makes the mean of `admissible` below 1: violated.
  seeds[1]["admissible"] = 0;
  seeds[1]["ucs_to_tensile_ratio"] = 2;  // mean 10, 5 below the minimum 15 over a band of 6.5
  Evaluation bad;
  score(s, seeds, bad);
  CHECK(bad.g[2] == Approx(0.5));
  CHECK_FALSE(bad.feasible);
  CHECK(bad.objective == Approx(0.25 + (5 / 6.5) * (5 / 6.5)));
  // COBYLA takes the constraints as constraints; the bounds-only algorithms see them as a penalty.
  CHECK(merit(s, bad, 1e3) == Approx(bad.objective));
  Spec bob = s;
  bob.algorithm = "bobyqa";
  bob.penalty = 100;
  CHECK(merit(bob, bad, 1e3) == Approx(bad.objective + 100 * 0.25));
  // A point whose runs were refused has no objective: the fallback.
  Evaluation refused;
  refused.runs_ok = false;
  score(s, {}, refused);
  CHECK_FALSE(refused.feasible);
  CHECK(merit(bob, refused, 1e3) == 1e3);
}

TEST_CASE("calibrate: an objective figure missing from a seed makes the point infeasible, named", "[calibrate]") {
  Spec s = synthetic();
  s.constraints.clear();
  Evaluation e;
  score(s, {{{"ucs", 200e6}, {"young_modulus", 69e9}, {"ucs_to_tensile_ratio", 20}}, {{"ucs", 200e6}, {"ucs_to_tensile_ratio", 20}}}, e);
  CHECK_FALSE(e.feasible);
  CHECK_THAT(e.reason, Catch::Contains("young_modulus"));
}

TEST_CASE("calibrate: a Brazilian disc that did not split through its centre is a seed not measured", "[calibrate]") {
  Spec s = synthetic();
  s.constraints.clear();
  s.figures.push_back({"brazilian_strength", 1, 9.3e6, 1.395e6, false});
  std::vector<std::map<std::string, double>> seeds = {
      {{"ucs", 200e6}, {"young_modulus", 69e9}, {"ucs_to_tensile_ratio", 20}, {"brazilian_strength", 9.3e6}, {"brazilian_split", 1}},
      {{"ucs", 200e6}, {"young_modulus", 69e9}, {"ucs_to_tensile_ratio", 20}, {"brazilian_strength", 9.3e6}, {"brazilian_split", 1}}};
  Evaluation valid;
  score(s, seeds, valid);
  CHECK(valid.feasible);
  CHECK(valid.objective == Approx(0.0));
  // The second disc failed under a jaw at 2.6 MPa: not a tensile strength, so not averaged in; the point lacks it.
  seeds[1]["brazilian_strength"] = 2.6e6;
  seeds[1]["brazilian_split"] = 0;
  Evaluation e;
  score(s, seeds, e);
  CHECK(e.mean["brazilian_strength"] == Approx(9.3e6));
  CHECK_FALSE(e.feasible);
  CHECK_THAT(e.reason, Catch::Contains("brazilian_strength not measured in every seed"));
  // A seed that says nothing of the split (a figure set from elsewhere) is averaged as it is.
  seeds[1].erase("brazilian_split");
  Evaluation unsaid;
  score(s, seeds, unsaid);
  CHECK(unsaid.feasible);
  CHECK(unsaid.mean["brazilian_strength"] == Approx(5.95e6));
}

TEST_CASE("calibrate: bands from the targets file: relative, absolute, range, minimum, and none without one", "[calibrate]") {
  const YAML::Node t = YAML::Load(
      "{ucs: {value: 200.0e6, tolerance: 0.1, relative: true}, nu: {value: 0.26, tolerance: 0.05, relative: false},"
      " ci: {value: 0.45, range: [0.35, 0.55]}, ratio: {value: 21.5, minimum: 15}, c: {value: 30.0e6}}");
  Figure f;
  REQUIRE(figure_from_target(t["ucs"], f));
  CHECK(f.target == 200e6);
  CHECK(f.band == Approx(20e6));
  REQUIRE(figure_from_target(t["nu"], f));
  CHECK(f.band == Approx(0.05));
  REQUIRE(figure_from_target(t["ci"], f));
  CHECK(f.target == 0.45);
  CHECK(f.band == Approx(0.1));
  Figure m;
  REQUIRE(figure_from_target(t["ratio"], m));
  CHECK(m.one_sided);
  CHECK(m.target == 15);
  CHECK(m.band == Approx(6.5));
  Figure none;
  CHECK_FALSE(figure_from_target(t["c"], none));
  CHECK(figure_value({{"a", 6}, {"b", 3}}, "a/b") == 2);
  CHECK(std::isnan(figure_value({{"a", 6}}, "a/b")));
  CHECK(cache_key({1.5e7, 0.1}) == "15000000,0.10000000000000001");
}

TEST_CASE("calibrate: a bad calibrate file is refused with file, line and key (exit 2)", "[calibrate][cli]") {
  const std::string dir = test::temp_dir("calibrate_bad");
  std::filesystem::create_directories(dir);
  const std::string suite = std::string(ROCKDEM_TESTS_DIR) + "/calibrate/tiny_suite.yaml";
  auto refused = [&](const std::string& name, const std::string& body, const std::string& expect) {
    const std::string path = dir + "/" + name + ".yaml";
    test::write_text(path, "calibrate: bad\nsuite: " + suite + "\n" + body);
    auto r = test::run_cli("calibrate " + path + " --quiet --out " + dir + "/out_" + name);
    INFO(name << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::StartsWith(path + ":"));
    CHECK_THAT(r.output, Catch::Contains(expect));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(dir + "/out_" + name + "/state.json"));
  };
  const std::string free = "free:\n  - {key: contact_law.tensile_strength, lo: 10 MPa, hi: 40 MPa}\n";
  refused("unknown_key", free + "sedes: 3\n", "sedes: unknown key");
  refused("unknown_free_key", "free:\n  - {key: contact_law.tensile_strength, lo: 10 MPa, hi: 40 MPa, lg: true}\n", "free[0].lg: unknown key");
  refused("lo_above_hi", "free:\n  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 40 MPa}\n", "must be below hi");
  refused("algorithm", free + "algorithm: newton\n", "algorithm: 'newton' is not allowed");
  refused("log_zero", "free:\n  - {key: contact_law.tensile_strength, lo: 0 MPa, hi: 40 MPa, log: true}\n", "log: true needs lo > 0");
  refused("constraint", free + "constraints:\n  - {figure: sigma_cd/ucs, min: 0.7, max: 0.9}\n", "exactly one of min, max or equals");
  refused("figure_no_band", free + "figures:\n  - {figure: cohesion}\n", "has no band");
  refused("no_free", "free: []\n", "at least one free parameter");
  refused("unknown_set_key", "free:\n  - {key: contact_law.tensile_strenth, lo: 10 MPa, hi: 40 MPa}\n", "tensile_strenth");
  refused("seeds", free + "seeds: [1, x]\n", "'x' is not a whole number");
}

TEST_CASE("calibrate: a seed's figures: suite.json's properties, then the suite's report, then each test's", "[calibrate]") {
  const std::string dir = test::temp_dir("calibrate_figures");
  std::filesystem::create_directories(dir + "/uniaxial");
  std::filesystem::create_directories(dir + "/biaxial");
  test::write_text(dir + "/suite.json", R"({"properties": {"ucs": 2.0e8, "crack_damage_ratio": 0.8},
    "tests": [{"name": "uniaxial", "folder": "uniaxial"}, {"name": "biaxial", "folder": "biaxial"}]})");
  test::write_text(dir + "/report.json", R"({"ucs": 1.0, "sigma_cd": 1.6e8, "bonds_broken": {"shear": 40, "tension": 10}})");
  test::write_text(dir + "/uniaxial/report.json", R"({"sigma_cd": 1.0, "tangent_modulus_at_half_peak": 60.0e9,
    "initial_tangent_modulus": 66.0e9, "admissible": true, "stages": [{"name": "x"}]})");
  test::write_text(dir + "/biaxial/report.json", R"({"tangent_modulus_at_half_peak": 1.0, "admissible": false, "broken_bond_fraction_at_half_peak": 0.01})");
  const auto f = figures_of(dir);
  CHECK(f.at("ucs") == 2.0e8);       // the suite's property, not its report's
  CHECK(f.at("sigma_cd") == 1.6e8);  // the suite's report before a test's
  CHECK(figure_value(f, "sigma_cd/ucs") == Approx(0.8));
  CHECK(figure_value(f, "tangent_modulus_at_half_peak/initial_tangent_modulus") == Approx(60.0 / 66.0));  // the first test's
  CHECK(f.at("broken_bond_fraction_at_half_peak") == 0.01);  // from the one test that has it
  CHECK(f.at("admissible") == 0);    // true only when every report that has it says so
  CHECK(figure_value(f, "bonds_broken.shear/bonds_broken.tension") == 4);
  CHECK_FALSE(f.count("stages"));
}
