// `rockdem calibrate` end to end on a tiny suite (240 discs, two seeds, four points), and its resume: a point
// already evaluated is read back, not run again.
#include <catch2/catch.hpp>

#include <filesystem>

#include "framework/json.hpp"
#include "support.hpp"

using namespace rockdem;
namespace fs = std::filesystem;

namespace {

// Every seed folder's suite.md, with its modification time: a rerun must leave them alone.
std::map<std::string, fs::file_time_type> suite_files(const std::string& dir) {
  std::map<std::string, fs::file_time_type> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename() == "suite.md") out[e.path().string()] = fs::last_write_time(e.path());
  return out;
}

}  // namespace

TEST_CASE("calibrate: a tiny suite calibrated end to end, then resumed without rerunning a point", "[calibrate][cli]") {
  const std::string out = test::temp_dir("calibrate_tiny");
  const std::string file = std::string(ROCKDEM_TESTS_DIR) + "/calibrate/tiny.yaml";
  auto r = test::run_cli("calibrate " + file + " --jobs 2 --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* f : {"calibrate.log", "calibrate.csv", "state.json", "result.md", "result.yaml", "convergence.svg"})
    CHECK(fs::is_regular_file(out + "/" + f));
  const Json state = read_json(out + "/state.json");
  const Json& evals = state["evaluations"];
  REQUIRE(evals.size() >= 3);
  REQUIRE(evals.size() <= 4);
  CHECK(fs::is_regular_file(out + "/eval_0000/seed_1/suite.md"));
  CHECK(fs::is_regular_file(out + "/eval_0000/seed_2/uniaxial/report.json"));
  // Every point: the seed mean and standard deviation of the suite's figures, and the objective from the UCS.
  for (const auto& e : evals) {
    CHECK(e["mean"].contains("ucs"));
    CHECK(e["sd"].contains("ucs"));
    CHECK(e["objective"].is_number());
  }
  CHECK(state["best"].is_number());
  // A progress line per evaluation, and a line of the log per evaluation (and its header).
  CHECK_THAT(r.output, Catch::Contains("calibrate tiny_calibration: eval 0000 contact_law.tensile_strength="));
  const std::string log = test::read_text(out + "/calibrate.log");
  CHECK(std::count(log.begin(), log.end(), '\n') == long(evals.size()) + 1);
  // Every constraint of the file is measured by the reports (a missing key would be said to be not measured).
  CHECK_THAT(log, !Catch::Contains("not measured"));
  CHECK_THAT(log, Catch::Contains("[admissible == true: 1 "));
  const std::string md = test::read_text(out + "/result.md");
  CHECK_THAT(md, Catch::Contains("Best feasible point"));
  CHECK_THAT(md, Catch::Contains("| ucs |"));
  CHECK_THAT(md, Catch::Contains("rockdem calibrate " + file));
  // result.yaml is a law file: a suite run loads it.
  const std::string law = test::read_text(out + "/result.yaml");
  CHECK_THAT(law, Catch::Contains("tensile_strength:"));
  CHECK_THAT(law, Catch::Contains("name: jiang_bond"));
  auto check = test::run_cli("check " + std::string(ROCKDEM_TESTS_DIR) + "/calibrate/tiny_suite.yaml --set law=" + out + "/result.yaml");
  CHECK(check.status == 0);

  // Run again on the same folder: every point is read back from state.json, nothing runs.
  const auto before = suite_files(out);
  auto again = test::run_cli("calibrate " + file + " --jobs 2 --resume --out " + out);
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK_THAT(again.output, Catch::Contains("read back from state.json"));
  CHECK(read_json(out + "/state.json")["evaluations"].size() == evals.size());
  CHECK(suite_files(out) == before);

  // Without state.json the evaluations' own folders are read back.
  fs::remove(out + "/state.json");
  auto folders = test::run_cli("calibrate " + file + " --jobs 2 --out " + out);
  INFO(folders.output);
  REQUIRE(folders.status == 0);
  CHECK_THAT(folders.output, Catch::Contains("read back from its folder"));
  CHECK(suite_files(out) == before);
  CHECK(read_json(out + "/state.json")["evaluations"] == evals);

  // A point killed halfway: its finished seed is kept, the other runs again.
  fs::remove(out + "/state.json");
  fs::remove(out + "/eval_0001/evaluation.json");
  fs::remove(out + "/eval_0001/seed_2.json");
  const auto seed1 = fs::last_write_time(out + "/eval_0001/seed_1/suite.md");
  auto killed = test::run_cli("calibrate " + file + " --jobs 2 --quiet --out " + out);
  INFO(killed.output);
  REQUIRE(killed.status == 0);
  CHECK(fs::last_write_time(out + "/eval_0001/seed_1/suite.md") == seed1);
  CHECK(fs::last_write_time(out + "/eval_0001/seed_2/suite.md") != before.at(out + "/eval_0001/seed_2/suite.md"));
  CHECK(read_json(out + "/state.json")["evaluations"][1]["mean"] == evals[1]["mean"]);  // the same runs, the same numbers

  // The folder of another set-up (other seeds) is refused, not mixed in.
  auto other = test::run_cli("calibrate " + file + " --seeds 3 --quiet --out " + out);
  CHECK(other.status == 2);
  CHECK_THAT(other.output, Catch::Contains("made by another calibration"));
}

TEST_CASE("calibrate: a point the runs refuse (exit 2) is infeasible, not an error, and the short form", "[calibrate][cli]") {
  const std::string out = test::temp_dir("calibrate_refused");
  const std::string dir = std::string(ROCKDEM_TESTS_DIR) + "/calibrate";
  fs::create_directories(out);
  // From 70°, COBYLA's first step (a quarter of the range) goes to 92.5°: the law refuses φ_b >= 90°.
  test::write_text(out + "/refuse.yaml", "calibrate: refuse\nsuite: " + dir + "/tiny_suite.yaml\nseeds: 1\nmax_evals: 3\n"
                   "free:\n  - {key: contact_law.bond_friction_angle, lo: 10 deg, hi: 100 deg, start: 70 deg}\n");
  auto r = test::run_cli("calibrate " + out + "/refuse.yaml --out " + out + "/run");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Catch::Contains("such points count as infeasible"));
  const Json evals = read_json(out + "/run/state.json")["evaluations"];
  REQUIRE(evals.size() == 3);
  CHECK(evals[0]["feasible"] == true);
  CHECK(evals[1]["feasible"] == false);
  CHECK(evals[1]["runs_ok"] == false);
  CHECK_THAT(evals[1]["reason"].get<std::string>(), Catch::Contains("refused (exit 2)"));
  CHECK(fs::is_regular_file(out + "/run/result.yaml"));

  // The short form: a suite, its targets and the free keys on the command line.
  auto short_form = test::run_cli("calibrate " + dir + "/tiny_suite.yaml --targets " + dir +
                                  "/tiny_targets.yaml --free contact_law.tensile_strength=1e7:4e7:log --seeds 1 --max-evals 2 --quiet --out " + out + "/short");
  INFO(short_form.output);
  REQUIRE(short_form.status == 0);
  CHECK(read_json(out + "/short/state.json")["evaluations"].size() == 2);
  CHECK_THAT(test::read_text(out + "/short/result.md"), Catch::Contains("--free contact_law.tensile_strength=1e7:4e7:log"));
  auto bad = test::run_cli("calibrate " + dir + "/tiny_suite.yaml --free contact_law.tensile_strength=4e7:1e7 --quiet --out " + out + "/bad");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Catch::Contains("lo must be below hi"));
}
