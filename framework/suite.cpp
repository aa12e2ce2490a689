#include "framework/suite.hpp"

#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "components/analysis/macro_properties.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace {

namespace fs = std::filesystem;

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
  YAML::Node report;
  double seconds = 0;
};

// The properties a suite (or a single test) yields, by the keys of the targets file.
using Properties = std::map<std::string, double>;

}  // namespace

ParamTable suite_table() {
  ParamTable t;
  t.string("suite", "suite name (its folder is runs/NAME)");
  t.string("description", "free text").optional();
  t.string("law", "law parameter set handed to every test (laws/NAME.yaml beside the tests)");
  t.string("targets", "lab figures the results are tabled against, relative to the suite").optional();
  t.block_list("tests", "the tests: {name, scenario, vars: {...}, set: [key=value, ...]}");
  return t;
}

ParamTable suite_test_table() {
  ParamTable t;
  t.string("name", "test name (its subfolder)");
  t.string("scenario", "the test's scenario, relative to the suite");
  t.block("vars", "values for the scenario's vars (e.g. confining: 10 MPa)").optional();
  t.string_list("set", "further overrides, as with --set").def_list({});
  return t;
}

namespace {

SuiteSpec parse_suite(const std::string& path, const std::vector<std::string>& sets) {
  // Only `law=` applies to the suite file itself; every --set is handed on to the tests.
  std::vector<std::string> own;
  for (const auto& s : sets)
    if (s.starts_with("law=")) own.push_back(s);
  ConfigNode root = ConfigTree::load_file(path, own);
  Params p = suite_table().read(root);
  SuiteSpec spec;
  spec.name = p.str("suite");
  spec.law = p.str("law");
  spec.folder = fs::path(path).parent_path().string();
  if (p.has("description")) spec.description = p.str("description");
  if (p.has("targets")) {
    spec.targets = (fs::path(spec.folder) / p.str("targets")).string();
    if (!fs::is_regular_file(spec.targets)) p.node("targets").fail("no such targets file '" + spec.targets + "'");
  }
  ConfigNode tests = root.child("tests");
  if (tests.size() == 0) tests.fail("a suite needs at least one test");
  for (size_t k = 0; k < tests.size(); ++k) {
    Params tp = suite_test_table().read(tests.at(k));
    TestEntry e;
    e.name = tp.str("name");
    for (const auto& other : spec.tests)
      if (other.name == e.name) tp.node("name").fail("two tests are named '" + e.name + "'");
    e.scenario = (fs::path(spec.folder) / tp.str("scenario")).string();
    if (!fs::is_regular_file(e.scenario)) tp.node("scenario").fail("no such scenario '" + e.scenario + "'");
    e.sets = tp.list("set");
    for (const auto& set : vars_overrides(tests.at(k).child("vars"))) e.sets.push_back(set);
    e.sets.push_back("law=" + spec.law);
    for (const auto& s : sets) e.sets.push_back(s);
    spec.tests.push_back(e);
  }
  return spec;
}

double get(const YAML::Node& n, const char* key) {
  return n && n[key] && n[key].IsScalar() && n[key].Scalar() != "null" ? n[key].as<double>() : std::nan("");
}

bool is_test(const YAML::Node& report, const char* test) {
  return report && report["test"] && report["test"].Scalar() == test;
}

// The macro properties of a set of tests, named as in the targets file.
Properties properties_of(const std::vector<TestResult>& results, std::vector<std::pair<double, double>>* peaks = nullptr) {
  Properties p;
  std::vector<std::pair<double, double>> envelope;
  for (const auto& r : results) {
    const YAML::Node& rep = r.report;
    if (!rep || rep["error"]) continue;
    if (is_test(rep, "compression")) {
      const double s3 = get(rep, "confining_stress"), s1 = get(rep, "peak_stress");
      if (std::isfinite(s1)) envelope.push_back({s3, s1});
      if (rep["ucs"] && !p.count("ucs")) {
        p["ucs"] = get(rep, "ucs");
        p["young_modulus"] = get(rep, "young_modulus");
        p["poisson_ratio"] = get(rep, "poisson_ratio");
        p["crack_initiation_ratio"] = get(rep, "sigma_ci") / p["ucs"];
        p["crack_initiation_ratio_bond_breakage"] = get(rep, "sigma_ci_bond_breakage") / p["ucs"];
        p["crack_damage_ratio"] = get(rep, "sigma_cd") / p["ucs"];
      }
    } else if (is_test(rep, "brazilian")) {
      p["brazilian_strength"] = get(rep, "tensile_strength");
      p["brazilian_split"] = rep["split_through_centre"] && rep["split_through_centre"].as<bool>() ? 1 : 0;
    } else if (is_test(rep, "direct_tension")) {
      p["direct_tensile_strength"] = get(rep, "tensile_strength");
    }
  }
  if (envelope.size() >= 2) {
    const analysis::MohrCoulomb mc = analysis::fit_mohr_coulomb(envelope);
    p["friction_angle"] = mc.friction_angle * 180 / std::numbers::pi;
    p["cohesion"] = mc.cohesion;
    p["envelope_r2"] = mc.r2;
  }
  // A disc that failed under a platen has no Brazilian strength to divide by.
  if (p.count("ucs") && p.count("brazilian_strength") && p["brazilian_split"] > 0) p["ucs_to_tensile_ratio"] = p["ucs"] / p["brazilian_strength"];
  if (p.count("ucs") && p.count("direct_tensile_strength")) p["ucs_to_direct_tensile_ratio"] = p["ucs"] / p["direct_tensile_strength"];
  if (peaks) *peaks = envelope;
  return p;
}

// Display: the unit each property is shown in.
struct Shown {
  const char* key;
  const char* label;
  double scale;
  const char* unit;
};
const Shown shown[] = {
    {"young_modulus", "E", 1e9, "GPa"},
    {"poisson_ratio", "ν", 1, ""},
    {"ucs", "UCS", 1e6, "MPa"},
    {"crack_initiation_ratio", "σ_ci / UCS", 1, ""},
    {"crack_initiation_ratio_bond_breakage", "σ_ci (bond breakage) / UCS", 1, ""},
    {"crack_damage_ratio", "σ_cd / UCS", 1, ""},
    {"brazilian_strength", "Brazilian σ_t", 1e6, "MPa"},
    {"direct_tensile_strength", "direct tensile strength", 1e6, "MPa"},
    {"friction_angle", "friction angle φ", 1, "°"},
    {"cohesion", "cohesion c", 1e6, "MPa"},
    {"envelope_r2", "R² of the envelope fit", 1, ""},
    {"ucs_to_tensile_ratio", "σ_c / σ_t (Brazilian)", 1, ""},
    {"ucs_to_direct_tensile_ratio", "σ_c / σ_t (direct tension)", 1, ""},
};

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

// Whether a value is within the target's band: a relative or absolute tolerance, a range or a minimum.
std::string verdict(const YAML::Node& t, double v) {
  if (!t || !std::isfinite(v)) return "";
  if (t["range"]) return v >= t["range"][0].as<double>() && v <= t["range"][1].as<double>() ? "yes" : "no";
  if (t["minimum"]) return v >= t["minimum"].as<double>() ? "yes" : "no";
  if (!t["tolerance"]) return "";
  const double target = t["value"].as<double>(), tol = t["tolerance"].as<double>();
  const bool relative = !t["relative"] || t["relative"].as<bool>();
  return std::abs(v - target) <= (relative ? tol * std::abs(target) : tol) ? "yes" : "no";
}

std::string band(const YAML::Node& t, const Shown& s) {
  if (!t) return "";
  if (t["range"]) return fmt(t["range"][0].as<double>() / s.scale) + "–" + fmt(t["range"][1].as<double>() / s.scale);
  if (t["minimum"]) return "≥ " + fmt(t["minimum"].as<double>() / s.scale);
  if (!t["tolerance"]) return "";
  const bool relative = !t["relative"] || t["relative"].as<bool>();
  return "± " + (relative ? fmt(100 * t["tolerance"].as<double>()) + " %" : fmt(t["tolerance"].as<double>() / s.scale));
}

// One table: a column per run (law), the lab target, and for each run the ratio to the target and whether it
// is within the band.
std::string table(const std::vector<std::string>& columns, const std::vector<Properties>& props, const YAML::Node& targets) {
  std::ostringstream md;
  md << "| property |";
  for (const auto& c : columns) md << " " << c << " |";
  md << " lab | band |";
  for (const auto& c : columns) md << " " << c << " / lab | " << c << " in band |";
  md << " source |\n|---|";
  for (size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "---|---|";
  for (size_t k = 0; k < columns.size(); ++k) md << "---|---|";
  md << "---|\n";
  for (const Shown& s : shown) {
    bool any = false;
    for (const auto& p : props) any = any || p.count(s.key);
    if (!any) continue;
    const YAML::Node t = targets ? targets[s.key] : YAML::Node();
    const double lab = t && t["value"] && t["value"].IsScalar() ? t["value"].as<double>() : std::nan("");
    md << "| " << s.label << (s.unit[0] ? std::string(" [") + s.unit + "]" : "") << " |";
    // A Brazilian test that did not split through the centre is shown, marked, and judged invalid.
    auto invalid = [&](const Properties& p) {
      return std::string(s.key) == "brazilian_strength" && p.count("brazilian_split") && p.at("brazilian_split") == 0;
    };
    for (const auto& p : props)
      md << " " << fmt(p.count(s.key) ? p.at(s.key) / s.scale : std::nan("")) << (invalid(p) ? " (failed under a platen)" : "") << " |";
    md << " " << fmt(lab / s.scale) << " | " << band(t, s) << " |";
    for (const auto& p : props) {
      const double v = p.count(s.key) ? p.at(s.key) : std::nan("");
      md << " " << fmt(v / lab, 3) << " | " << (invalid(p) ? "invalid" : verdict(t, v)) << " |";
    }
    md << " " << (t && t["source"] ? t["source"].Scalar() : "") << " |\n";
  }
  return md.str();
}

std::string json_of(const Properties& p) {
  std::ostringstream os;
  os.precision(10);
  os << "{";
  bool first = true;
  for (const auto& [k, v] : p) {
    if (!std::isfinite(v)) continue;
    os << (first ? "" : ", ") << "\"" << k << "\": " << v;
    first = false;
  }
  os << "}";
  return os.str();
}

struct CurvePoints {
  std::vector<double> strain, stress;
};

CurvePoints read_curve(const std::string& dir) {
  CurvePoints c;
  std::ifstream in(dir + "/curve.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'a') continue;  // the facts line and the column names
    std::istringstream ls(line);
    std::string a, b, s;
    std::getline(ls, a, ',');
    std::getline(ls, b, ',');
    std::getline(ls, s, ',');
    try {
      c.strain.push_back(100 * std::stod(a));
      c.stress.push_back(std::stod(s) / 1e6);
    } catch (...) {
      break;
    }
  }
  return c;
}

std::string test_kind(const YAML::Node& rep) {
  if (!rep || !rep["test"]) return "";
  return rep["test"].Scalar();
}

YAML::Node load_targets(const std::string& file) {
  if (file.empty()) return YAML::Node();
  try {
    return YAML::LoadFile(file)["targets"];
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": (yaml): " + e.msg);
  }
}

// The test's report, or why there is none.
void collect(TestResult& r) {
  if (!r.error.empty()) return;
  if (fs::is_regular_file(r.dir + "/report.json")) r.report = YAML::LoadFile(r.dir + "/report.json");
  else r.error = "no report.json (the scenario has no report recorder)";
}

// Several tests at once, each in its own `rockdem run` process: small specimens do not gain from threads,
// and separate processes share nothing (HDF5 as Debian builds it is not thread-safe). A test's numbers do not
// depend on what runs beside it.
void run_in_processes(const SuiteSpec& spec, const SuiteOptions& opt, std::vector<TestResult>& results) {
  using clock = std::chrono::steady_clock;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string cache = opt.specimen_cache.empty() ? opt.out_dir : opt.specimen_cache;
  std::map<pid_t, std::pair<size_t, clock::time_point>> running;
  size_t next = 0, done = 0;
  while (done < spec.tests.size()) {
    while (next < spec.tests.size() && running.size() < size_t(opt.jobs)) {
      std::vector<std::string> args = {self, "run", spec.tests[next].scenario, "--out", results[next].dir, "--quiet",
                                        "--threads", std::to_string(opt.threads), "--specimen-cache", cache};
      for (const auto& set : spec.tests[next].sets) args.insert(args.end(), {"--set", set});
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (!opt.quiet) std::fprintf(stderr, "suite %s: test %zu/%zu %s (%s) started\n", spec.name.c_str(), next + 1, spec.tests.size(),
                                   results[next].name.c_str(), spec.law.c_str());
      const pid_t pid = fork();
      if (pid == 0) {
        std::freopen("/dev/null", "w", stderr);
        execv(self.c_str(), argv.data());
        _exit(127);
      }
      if (pid < 0) throw SimulationError("suite: cannot start a process for test " + results[next].name);
      running[pid] = {next++, clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw SimulationError("suite: lost track of a test process");
    auto it = running.find(pid);
    if (it == running.end()) continue;
    TestResult& r = results[it->second.first];
    r.seconds = std::chrono::duration<double>(clock::now() - it->second.second).count();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 0) {
      // The run's log ends with its error.
      std::ifstream log(r.dir + "/log.txt");
      std::string line, last = "exit status " + std::to_string(code);
      while (std::getline(log, line))
        if (line.find("error:") != std::string::npos) last = line.substr(line.find("error:") + 7);
      r.error = last;
    }
    collect(r);
    running.erase(it);
    ++done;
    if (!opt.quiet) std::fprintf(stderr, "suite %s: test %s %s in %.1f s\n", spec.name.c_str(), r.name.c_str(), r.error.empty() ? "done" : "FAILED", r.seconds);
  }
}

// Every test is built (validated) before any runs: a typo in the last one must not cost the others' time.
std::vector<Scenario> build_tests(const SuiteSpec& spec) {
  std::vector<Scenario> built;
  for (const auto& t : spec.tests) built.push_back(Scenario::build(ConfigTree::load_file(t.scenario, t.sets)));
  return built;
}

std::vector<TestResult> run_tests(const SuiteSpec& spec, std::vector<Scenario>& built, const SuiteOptions& opt) {
  std::vector<TestResult> results(spec.tests.size());
  for (size_t k = 0; k < spec.tests.size(); ++k) {
    results[k].name = spec.tests[k].name;
    results[k].dir = opt.out_dir + "/" + results[k].name;
  }
  if (opt.jobs > 1 && spec.tests.size() > 1) {
    run_in_processes(spec, opt, results);
    return results;
  }
  for (size_t k = 0; k < spec.tests.size(); ++k) {
    TestResult& r = results[k];
    RunOptions ro;
    ro.out_dir = r.dir;
    ro.quiet = opt.quiet;
    ro.threads = opt.threads;
    ro.specimen_cache = opt.specimen_cache.empty() ? opt.out_dir : opt.specimen_cache;
    if (!opt.quiet) std::fprintf(stderr, "suite %s: test %zu/%zu %s (%s)\n", spec.name.c_str(), k + 1, spec.tests.size(), r.name.c_str(), spec.law.c_str());
    const auto t0 = std::chrono::steady_clock::now();
    try {
      built[k].run(ro);
    } catch (const SimulationError& e) {
      r.error = e.what();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    collect(r);
  }
  return results;
}

std::string unique_folder(const std::string& base) {
  std::string dir = base;
  for (int k = 2; fs::exists(dir); ++k) dir = base + "-" + std::to_string(k);
  return dir;
}

// The suite's report.json, with the keys of a test's report where they apply to the suite as a whole: the
// uniaxial test's E, ν, UCS and marked stresses, the Brazilian strength as `tensile_strength`, the envelope's
// φ (degrees) and c, σ_c/σ_t, and the bond breaks by mode summed over the tests.
std::string suite_report(const SuiteSpec& spec, const std::vector<TestResult>& results, const Properties& props) {
  std::ostringstream os;
  os.precision(10);
  os << "{\n  \"suite\": \"" << spec.name << "\",\n  \"law\": \"" << spec.law << "\"";
  const YAML::Node* uniaxial = nullptr;
  for (const auto& r : results)
    if (r.report && r.report["ucs"] && !uniaxial) uniaxial = &r.report;
  if (uniaxial) {
    os << ",\n  \"specimen_hash\": \"" << (*uniaxial)["specimen_hash"].Scalar() << "\"";
    for (const char* key : {"young_modulus", "poisson_ratio", "ucs", "peak_stress", "sigma_cc", "sigma_ci", "sigma_cd"})
      if (std::isfinite(get(*uniaxial, key))) os << ",\n  \"" << key << "\": " << get(*uniaxial, key);
    os << ",\n  \"confining_stress\": 0";
  }
  const std::pair<const char*, const char*> from_props[] = {{"tensile_strength", "brazilian_strength"},
                                                            {"direct_tensile_strength", "direct_tensile_strength"},
                                                            {"friction_angle", "friction_angle"},
                                                            {"cohesion", "cohesion"},
                                                            {"ucs_to_tensile_ratio", "ucs_to_tensile_ratio"}};
  for (const auto& [key, prop] : from_props)
    if (props.count(prop) && std::isfinite(props.at(prop))) os << ",\n  \"" << key << "\": " << props.at(prop);
  std::map<std::string, long> broken;
  for (const auto& r : results)
    if (r.report && r.report["bonds_broken"])
      for (const auto& it : r.report["bonds_broken"]) broken[it.first.Scalar()] += it.second.as<long>();
  os << ",\n  \"bonds_broken\": {";
  bool first = true;
  for (const auto& [mode, n] : broken) os << (first ? "" : ", ") << "\"" << mode << "\": " << n, first = false;
  os << "}\n}\n";
  return os.str();
}

}  // namespace

bool is_suite_file(const std::string& path) {
  if (!path.ends_with(".yaml") && !path.ends_with(".yml")) return false;
  try {
    YAML::Node n = YAML::LoadFile(path);
    return n.IsMap() && n["suite"].IsDefined();
  } catch (const YAML::Exception&) {
    return false;  // the scenario loader reports the malformed file with its line
  }
}

void check_suite(const std::string& path, const std::vector<std::string>& sets) {
  build_tests(parse_suite(path, sets));
}

std::string run_suite(const std::string& path, const SuiteOptions& in) {
  const SuiteSpec spec = parse_suite(path, in.sets);
  SuiteOptions opt = in;
  if (opt.out_dir.empty()) opt.out_dir = unique_folder("runs/" + spec.name);
  const YAML::Node targets = load_targets(spec.targets);
  std::vector<Scenario> built = build_tests(spec);
  fs::create_directories(opt.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<TestResult> results = run_tests(spec, built, opt);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::pair<double, double>> peaks;
  const Properties props = properties_of(results, &peaks);

  std::ostringstream md, json;
  json.precision(10);
  md << "# Suite " << spec.name << ": law `" << spec.law << "`\n\n" << (spec.description.empty() ? "" : spec.description + "\n\n");
  md << table({spec.law}, {props}, targets);
  md << "\nσ_c / σ_t is UCS over the Brazilian strength (as the lab ratio is); φ and c are fitted to the peaks of the "
        "compression tests (σ1 = a + b·σ3, sin φ = (b − 1)/(b + 1)).\n\n| test | law | specimen hash | particles | "
        "wall time [s] | result |\n|---|---|---|---|---|---|\n";
  json << "{\n  \"suite\": \"" << spec.name << "\",\n  \"law\": \"" << spec.law << "\",\n  \"properties\": " << json_of(props)
       << ",\n  \"wall_seconds\": " << total << ",\n  \"tests\": [";
  bool failed = false;
  for (size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const std::string hash = r.report && r.report["specimen_hash"] ? r.report["specimen_hash"].Scalar() : "";
    const std::string particles = r.report && r.report["particles"] ? r.report["particles"].Scalar() : "";
    md << "| [" << r.name << "](" << r.name << "/report.md) | " << spec.law << " | `" << hash << "` | " << particles << " | "
       << fmt(r.seconds, 3) << " | " << (r.error.empty() ? "ok" : "failed: " + r.error) << " |\n";
    json << (k ? ", " : "") << "{\"name\": \"" << r.name << "\", \"folder\": \"" << r.name << "\", \"wall_seconds\": " << r.seconds
         << ", \"specimen_hash\": \"" << hash << "\", \"ok\": " << (r.error.empty() ? "true" : "false") << "}";
    failed = failed || !r.error.empty();
  }
  json << "]\n}\n";
  md << "\nWhole suite: " << fmt(total, 3) << " s.\n\n![curves and envelope](suite.svg)\n";

  // Pictures: the compression curves of every test, the tension curves, and the envelope with its fit.
  svg::Chart comp{"compression tests", "axial strain [%]", "axial stress σ1 [MPa]", {}, {}};
  svg::Chart tens{"tensile tests", "strain [%]", "stress [MPa]", {}, {}};
  for (const auto& r : results) {
    if (!r.error.empty()) continue;
    const CurvePoints c = read_curve(r.dir);
    svg::Line l{r.name, c.strain, c.stress};
    (test_kind(r.report) == "compression" ? comp : tens).lines.push_back(l);
  }
  std::vector<svg::Chart> charts;
  if (!comp.lines.empty()) charts.push_back(comp);
  if (!tens.lines.empty()) charts.push_back(tens);
  if (peaks.size() >= 2 && props.count("friction_angle")) {
    svg::Chart env{"peak strength envelope", "σ3 [MPa]", "σ1 at the peak [MPa]", {}, {}};
    svg::Line pts{"tests", {}, {}, true}, fit{"Mohr–Coulomb fit", {}, {}};
    double smax = 0;
    for (const auto& [s3, s1] : peaks) pts.x.push_back(s3 / 1e6), pts.y.push_back(s1 / 1e6), smax = std::max(smax, s3);
    const double sphi = std::sin(props.at("friction_angle") * std::numbers::pi / 180), c = props.at("cohesion");
    const double b = (1 + sphi) / (1 - sphi), a = 2 * c * std::cos(std::asin(sphi)) / (1 - sphi);
    for (double s3 : {0.0, smax}) fit.x.push_back(s3 / 1e6), fit.y.push_back((a + b * s3) / 1e6);
    env.lines = {pts, fit};
    charts.push_back(env);
  }
  if (!charts.empty()) write_whole(opt.out_dir + "/suite.svg", svg::document(charts));
  write_whole(opt.out_dir + "/suite.json", json.str());
  write_whole(opt.out_dir + "/report.json", suite_report(spec, results, props));
  write_whole(opt.out_dir + "/suite.md", md.str());
  if (failed) throw SimulationError("suite " + spec.name + ": a test failed (see " + opt.out_dir + "/suite.md)");
  return opt.out_dir;
}

namespace {

// The inner <svg ...> of a picture, placed at (x, y): crack maps set side by side in one document.
std::string embed(const std::string& file, double x, double y, double& width, double& height) {
  std::ifstream in(file);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  auto attr = [&](const char* name) {
    const size_t p = s.find(std::string(name) + "='");
    if (p == std::string::npos) return 0.0;
    return std::stod(s.substr(p + std::strlen(name) + 2));
  };
  width = attr("width");
  height = attr("height");
  const size_t open = s.find('>');
  const size_t close = s.rfind("</svg>");
  if (open == std::string::npos || close == std::string::npos) return "";
  std::ostringstream o;
  o << "<svg x='" << x << "' y='" << y << "' width='" << width << "' height='" << height << "'>" << s.substr(open + 1, close - open - 1)
    << "</svg>\n";
  return o.str();
}

}  // namespace

std::string run_compare(const std::string& path, const std::vector<std::string>& laws, const SuiteOptions& in) {
  if (laws.size() < 2) throw ConfigError(path + ": compare needs at least two laws (--laws a,b)");
  const bool suite = is_suite_file(path);
  SuiteOptions opt = in;
  std::string stem = fs::path(path).stem().string();
  if (opt.out_dir.empty()) opt.out_dir = unique_folder("runs/compare-" + stem);
  // One specimen cache for all laws: the specimen is built once and every law loads the same file.
  opt.specimen_cache = opt.out_dir;
  // Every law's runs are built (validated) before any runs: a misspelt law must not cost the first law's time.
  // A single scenario is run as a suite of one test.
  std::vector<SuiteSpec> specs;
  std::vector<std::vector<Scenario>> built;
  YAML::Node targets;
  for (const auto& law : laws) {
    std::vector<std::string> sets = opt.sets;
    sets.push_back("law=" + law);
    if (suite) {
      specs.push_back(parse_suite(path, sets));
      targets = load_targets(specs.back().targets);
    } else {
      SuiteSpec one;
      one.name = stem;
      one.law = law;
      one.tests.push_back({stem, path, sets});
      specs.push_back(one);
      const YAML::Node root = YAML::LoadFile(path);
      if (root["targets"]) targets = load_targets((fs::path(path).parent_path() / root["targets"].Scalar()).string());
    }
    built.push_back(build_tests(specs.back()));
  }
  std::vector<std::vector<TestResult>> per_law;
  std::vector<double> seconds;
  for (size_t k = 0; k < laws.size(); ++k) {
    SuiteOptions lo = opt;
    lo.out_dir = opt.out_dir + "/" + laws[k];
    fs::create_directories(lo.out_dir);
    const auto t0 = std::chrono::steady_clock::now();
    per_law.push_back(run_tests(specs[k], built[k], lo));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::vector<Properties> props;
  for (const auto& results : per_law) props.push_back(properties_of(results));
  // A single test that is not the uniaxial one still has figures worth a row: its peak and tensile strength.
  if (!suite)
    for (size_t k = 0; k < laws.size(); ++k) {
      const YAML::Node& rep = per_law[k][0].report;
      if (rep && !rep["ucs"] && std::isfinite(get(rep, "young_modulus"))) props[k]["young_modulus"] = get(rep, "young_modulus");
    }

  std::ostringstream md, json;
  json.precision(10);
  md << "# Comparison of laws on " << (suite ? "the suite " : "") << "`" << path << "`\n\n" << table(laws, props, targets);
  md << "\n| test |";
  for (const auto& l : laws) md << " " << l << ": specimen hash | " << l << ": wall time [s] |";
  md << " identical specimen |\n|---|";
  for (size_t k = 0; k < laws.size(); ++k) md << "---|---|";
  md << "---|\n";
  bool all_identical = true;
  for (size_t t = 0; t < per_law[0].size(); ++t) {
    md << "| " << per_law[0][t].name << " |";
    std::string first;
    bool same = true;
    for (size_t k = 0; k < laws.size(); ++k) {
      const auto& r = per_law[k][t];
      const std::string hash = r.report && r.report["specimen_hash"] ? r.report["specimen_hash"].Scalar() : "";
      if (k == 0) first = hash;
      same = same && !hash.empty() && hash == first;
      md << " `" << hash << "` | " << fmt(r.seconds, 3) << (r.error.empty() ? "" : " (failed: " + r.error + ")") << " |";
    }
    all_identical = all_identical && same;
    md << " " << (same ? "yes" : "NO") << " |\n";
  }
  md << "\nWall time of each law's runs:";
  for (size_t k = 0; k < laws.size(); ++k) md << " " << laws[k] << " " << fmt(seconds[k], 3) << " s" << (k + 1 < laws.size() ? ";" : ".");
  md << "\n\n![curves](compare.svg)\n\n![crack maps](cracks.svg)\n";
  json << "{\n  \"scenario\": \"" << path << "\",\n  \"identical_specimens\": " << (all_identical ? "true" : "false") << ",\n  \"laws\": {";
  for (size_t k = 0; k < laws.size(); ++k)
    json << (k ? ", " : "") << "\"" << laws[k] << "\": {\"properties\": " << json_of(props[k]) << ", \"wall_seconds\": " << seconds[k] << "}";
  json << "}\n}\n";

  // One chart per test with every law's curve; the crack maps of each test in a row, one per law.
  std::vector<svg::Chart> charts;
  for (size_t t = 0; t < per_law[0].size(); ++t) {
    const std::string kind = test_kind(per_law[0][t].report);
    svg::Chart c{per_law[0][t].name, "axial strain [%]", kind == "compression" ? "axial stress [MPa]" : "stress [MPa]", {}, {}};
    for (size_t k = 0; k < laws.size(); ++k) {
      if (!per_law[k][t].error.empty()) continue;
      const CurvePoints cp = read_curve(per_law[k][t].dir);
      c.lines.push_back({laws[k], cp.strain, cp.stress});
    }
    charts.push_back(c);
  }
  write_whole(opt.out_dir + "/compare.svg", svg::document(charts));
  std::ostringstream cracks;
  double y = 0, total_w = 0;
  std::string body;
  for (size_t t = 0; t < per_law[0].size(); ++t) {
    double x = 0, row_h = 0;
    body += "<text x='10' y='" + svg::detail::num(y + 20) + "' font-size='14'>" + per_law[0][t].name + "</text>\n";
    for (size_t k = 0; k < laws.size(); ++k) {
      double w = 0, h = 0;
      body += "<text x='" + svg::detail::num(x + 10) + "' y='" + svg::detail::num(y + 40) + "' font-size='13'>" + laws[k] + "</text>\n";
      body += embed(per_law[k][t].dir + "/crack_map.svg", x, y + 50, w, h);
      x += std::max(w, 320.0) + 20;
      row_h = std::max(row_h, h);
    }
    total_w = std::max(total_w, x);
    y += row_h + 60;
  }
  cracks << "<svg xmlns='http://www.w3.org/2000/svg' width='" << total_w << "' height='" << y
         << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n" << body << "</svg>\n";
  write_whole(opt.out_dir + "/cracks.svg", cracks.str());
  write_whole(opt.out_dir + "/compare.json", json.str());
  write_whole(opt.out_dir + "/compare.md", md.str());
  for (const auto& results : per_law)
    for (const auto& r : results)
      if (!r.error.empty()) throw SimulationError("compare: a run failed (see " + opt.out_dir + "/compare.md)");
  return opt.out_dir;
}

}  // namespace rockdem
