#pragma once
// What suites and comparisons share: a suite's tests, running them (in this process or several), the
// properties their reports yield, and the table that sets them beside the lab targets.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/cli/suite.hpp"
#include "framework/json.hpp"
#include "framework/scenario.hpp"

namespace rockdem::suite {

struct TestEntry {
  std::string name, scenario;
  std::vector<std::string> sets;
};

struct SuiteSpec {
  std::string name, law, targets, description, folder;
  std::vector<TestEntry> tests;
};

// What one test left: its report, its wall time, or why it failed.
struct TestResult {
  std::string name, dir, error;
  Json report;  // null when there is none
  double seconds = 0;
};

// The properties a suite (or a single test) yields, by the keys of the targets file.
using Properties = std::map<std::string, double>;
// A Brazilian disc that did not split through its centre (no break within D/4 of it: it failed under a jaw or a
// platen) has no tensile strength by 2P/(πDt), as an invalid lab test has none: the suite table marks it, the
// ratio to it is not formed, and a calibration counts its seed as not measured.
inline bool brazilian_failed_off_centre(const Properties& p) { return p.count("brazilian_split") && p.at("brazilian_split") == 0; }

SuiteSpec parse_suite(const std::string& path, const std::vector<std::string>& sets);
// Every test is built (validated) before any runs: a typo in the last one must not cost the others' time.
std::vector<Scenario> build_tests(const SuiteSpec& spec);
std::vector<TestResult> run_tests(const SuiteSpec& spec, std::vector<Scenario>& built, const SuiteOptions& opt);

// The macro properties of a set of tests, named as in the targets file; `peaks` receives (σ3, σ1) of the
// compression tests.
Properties properties_of(const std::vector<TestResult>& results, std::vector<std::pair<double, double>>* peaks = nullptr);
// One table: a column per run (law), the lab target, and for each run the ratio to the target and whether it
// is within the band.
std::string table(const std::vector<std::string>& columns, const std::vector<Properties>& props, const YAML::Node& targets);
Json json_of(const Properties& p);
YAML::Node load_targets(const std::string& file);
std::string fmt(double v, int digits = 4);
// A test report's flags (report.json "flags"), comma-separated; "–" when it has none.
std::string flags_text(const Json& report);

// A test's analysed curve (curve.csv): strain in %, stress in MPa.
struct CurvePoints {
  std::vector<double> strain, lateral, stress;  // axial and lateral strain in %, stress in MPa
};
CurvePoints read_curve(const std::string& dir);
std::string test_kind(const Json& report);

}  // namespace rockdem::suite
