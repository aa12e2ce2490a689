#include "framework/cli/suite.hpp"

#include "framework/cli/engine.hpp"
#include "framework/cli/suite_parts.hpp"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "components/analysis/macro_properties.hpp"
#include "components/analysis/report_keys.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/locations.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

using namespace suite;
namespace fs = std::filesystem;
namespace key = report_keys;

ParamTable suite_table() {
  ParamTable t;
  t.string("suite", "suite name (its folder is runs/NAME)");
  t.string("description", "free text").optional();
  t.string("law", "law parameter set handed to every test (laws/NAME.yaml, found as a test's own `law:` is)");
  t.string("targets", "lab figures the results are tabled against: beside the suite, else in the shipped scenario folders or ROCKDEM_PATH").optional();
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

namespace suite {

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
  if (p.has("targets")) spec.targets = scenario_file_or_fail(p.node("targets"), spec.folder, "targets file");
  ConfigNode tests = root.child("tests");
  if (tests.size() == 0) tests.fail("a suite needs at least one test");
  std::set<std::string> taken;     // the vars of the --sets that some test has
  std::set<std::string> all_vars;  // every test's, for the message when none has one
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
    // The law is the suite's: a test that has no such law file is reported at the suite's `law`, not as the
    // --set that hands it on.
    const FileSearch law = find_scenario_file(fs::path(e.scenario).parent_path(), law_file_name(spec.law));
    if (law.found.empty()) p.node("law").fail("test " + e.name + " has " + missing_law_message(spec.law, law));
    e.sets.push_back("law=" + spec.law);
    // A var given to the whole suite goes to the tests that have it (a Brazilian test has no confining
    // stress); a var that no test has is the --set's error, as it is for one scenario. What a test has is what
    // the loader leaves it after the command line's other sets, a whole `vars={...}` block among them.
    std::vector<std::string> with_block = e.sets;
    for (const auto& s : sets)
      if (set_var_name(s.substr(0, s.find('='))).empty()) with_block.push_back(s);
    const std::vector<std::string> test_vars = ConfigTree::load_file(e.scenario, with_block).child("vars").keys();
    for (const auto& v : test_vars) all_vars.insert(v);
    for (const auto& s : sets) {
      const std::string key = s.substr(0, s.find('='));
      const std::string var = set_var_name(key);
      if (var.empty() || std::find(test_vars.begin(), test_vars.end(), var) != test_vars.end()) {
        e.sets.push_back(s);
        if (!var.empty()) taken.insert(var);
      }
    }
    spec.tests.push_back(e);
  }
  for (const auto& s : sets)
    if (const std::string var = set_var_name(s.substr(0, s.find('='))); !var.empty() && !taken.count(var))
    {
      std::string known;
      for (const auto& v : all_vars) known += (known.empty() ? "" : ", ") + v;
      throw ConfigError(path + ": --set " + s + ": no test of the suite has a var '" + var + "'" +
                        (known.empty() ? std::string(" (they have no vars)") : ", expected one of: " + known));
    }
  return spec;
}

namespace {

bool is_test(const Json& report, const char* test) { return json_string(report, key::test) == test; }

}  // namespace

Properties properties_of(const std::vector<TestResult>& results, std::vector<std::pair<double, double>>* peaks) {
  Properties p;
  std::vector<std::pair<double, double>> envelope;
  for (const auto& r : results) {
    const Json& rep = r.report;
    if (!rep.is_object() || rep.contains(key::error)) continue;
    if (is_test(rep, "compression")) {
      const double s3 = json_number(rep, key::confining_stress), s1 = json_number(rep, key::peak_stress);
      if (std::isfinite(s1)) envelope.push_back({s3, s1});
      if (rep.contains(key::ucs) && !p.count("ucs")) {
        p["ucs"] = json_number(rep, key::ucs);
        p["young_modulus"] = json_number(rep, key::young_modulus);
        p["poisson_ratio"] = json_number(rep, key::poisson_ratio);
        for (const char* k : {key::young_modulus_interior, key::poisson_ratio_interior, key::tangent_modulus_at_half_peak,
                              key::secant_modulus_at_half_peak, key::initial_tangent_modulus, key::broken_bond_fraction_at_half_peak})
          if (std::isfinite(json_number(rep, k))) p[k] = json_number(rep, k);
        p["crack_initiation_ratio"] = json_number(rep, key::sigma_ci) / p["ucs"];
        p["crack_initiation_ratio_bond_breakage"] = json_number(rep, key::sigma_ci_bond_breakage) / p["ucs"];
        p["crack_damage_ratio"] = json_number(rep, key::sigma_cd) / p["ucs"];
      }
    } else if (is_test(rep, "brazilian")) {
      p["brazilian_strength"] = json_number(rep, key::tensile_strength);
      p["brazilian_split"] = rep.value(key::split_through_centre, false) ? 1 : 0;
    } else if (is_test(rep, "direct_tension")) {
      p["direct_tensile_strength"] = json_number(rep, key::tensile_strength);
    }
  }
  if (envelope.size() >= 2) {
    const analysis::MohrCoulomb mc = analysis::fit_mohr_coulomb(envelope);
    p["friction_angle"] = mc.friction_angle * 180 / std::numbers::pi;
    p["cohesion"] = mc.cohesion;
    p["envelope_r2"] = mc.r2;
  }
  // A disc that failed under a platen has no Brazilian strength to divide by.
  if (p.count("ucs") && p.count("brazilian_strength") && !brazilian_failed_off_centre(p)) p["ucs_to_tensile_ratio"] = p["ucs"] / p["brazilian_strength"];
  if (p.count("ucs") && p.count("direct_tensile_strength")) p["ucs_to_direct_tensile_ratio"] = p["ucs"] / p["direct_tensile_strength"];
  if (peaks) *peaks = envelope;
  return p;
}

Json json_of(const Properties& p) {
  Json j = Json::object();
  for (const auto& [k, v] : p)
    if (std::isfinite(v)) j[k] = v;
  return j;
}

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
      const double axial = 100 * std::stod(a), lateral = 100 * std::stod(b), stress = std::stod(s) / 1e6;
      c.strain.push_back(axial);
      c.lateral.push_back(lateral);
      c.stress.push_back(stress);
    } catch (...) {
      break;
    }
  }
  return c;
}

std::string test_kind(const Json& rep) { return json_string(rep, key::test); }

YAML::Node load_targets(const std::string& file) {
  if (file.empty()) return YAML::Node();
  try {
    return YAML::LoadFile(file)["targets"];
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": (yaml): " + e.msg);
  }
}

namespace {

// The test's report, or why there is none.
void collect(TestResult& r) {
  if (!r.error.empty()) return;
  if (!fs::is_regular_file(r.dir + "/report.json")) {
    r.error = "no report.json (the scenario has no report recorder)";
    return;
  }
  try {
    r.report = read_json(r.dir + "/report.json");
  } catch (const ConfigError& e) {
    r.error = e.what();
  }
}

std::string specimen_cache_of(const SuiteOptions& opt) {
  return shared_specimen_cache(opt.out_dir, opt.specimen_cache);
}

// Several tests at once, each in its own `rockdem run` process: small specimens do not gain from threads.
void run_in_processes(const SuiteSpec& spec, const SuiteOptions& opt, std::vector<TestResult>& results) {
  const std::string cache = specimen_cache_of(opt);
  std::vector<ChildRun> runs;
  for (size_t k = 0; k < spec.tests.size(); ++k) {
    ChildRun c;
    c.args = {"run", spec.tests[k].scenario, "--out", results[k].dir, "--quiet", "--threads", std::to_string(opt.threads),
              "--specimen-cache", cache};
    for (const auto& set : spec.tests[k].sets) c.args.insert(c.args.end(), {"--set", set});
    c.log = results[k].dir + "/log.txt";
    runs.push_back(c);
  }
  EngineOptions engine;
  engine.kind = opt.engine;
  engine.jobs = opt.jobs;
  engine.slurm = opt.slurm;
  engine.quiet = opt.quiet;
  engine.work_dir = opt.out_dir + "/slurm";
  run_batch(
      runs, engine,
      [&](size_t k, const ChildResult& c) {
        TestResult& r = results[k];
        r.seconds = c.wall_seconds;
        r.error = c.error;
        collect(r);
        if (!opt.quiet)
          std::fprintf(stderr, "suite %s: test %s %s in %.1f s\n", spec.name.c_str(), r.name.c_str(), r.error.empty() ? "done" : "FAILED", r.seconds);
      },
      [&](size_t k) {
        if (!opt.quiet)
          std::fprintf(stderr, "suite %s: test %zu/%zu %s (%s) started\n", spec.name.c_str(), k + 1, spec.tests.size(),
                       results[k].name.c_str(), spec.law.c_str());
      });
}

}  // namespace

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
  if ((opt.jobs > 1 || opt.engine != "local") && spec.tests.size() > 1) {
    run_in_processes(spec, opt, results);
    return results;
  }
  for (size_t k = 0; k < spec.tests.size(); ++k) {
    TestResult& r = results[k];
    RunOptions ro;
    ro.out_dir = r.dir;
    ro.quiet = opt.quiet;
    ro.threads = opt.threads;
    ro.specimen_cache = specimen_cache_of(opt);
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

}  // namespace suite

namespace {

// The suite's report.json, with the keys of a test's report where they apply to the suite as a whole: the
// uniaxial test's E, ν, UCS and marked stresses, the Brazilian strength as `tensile_strength`, the envelope's
// φ (degrees) and c, σ_c/σ_t, and the bond breaks by mode summed over the tests.
Json suite_report(const SuiteSpec& spec, const std::vector<TestResult>& results, const Properties& props) {
  Json j;
  j[key::suite] = spec.name;
  j[key::law] = spec.law;
  const Json* uniaxial = nullptr;
  for (const auto& r : results)
    if (r.report.is_object() && r.report.contains(key::ucs) && !uniaxial) uniaxial = &r.report;
  if (uniaxial) {
    j[key::specimen_hash] = json_string(*uniaxial, key::specimen_hash);
    for (const char* k : {key::young_modulus, key::poisson_ratio, key::ucs, key::peak_stress, key::sigma_cc, key::sigma_ci, key::sigma_cd})
      if (std::isfinite(json_number(*uniaxial, k))) j[k] = json_number(*uniaxial, k);
    j[key::confining_stress] = 0;
  }
  const std::pair<const char*, const char*> from_props[] = {{key::tensile_strength, "brazilian_strength"},
                                                            {key::direct_tensile_strength, "direct_tensile_strength"},
                                                            {key::friction_angle, "friction_angle"},
                                                            {key::cohesion, "cohesion"},
                                                            {key::ucs_to_tensile_ratio, "ucs_to_tensile_ratio"}};
  for (const auto& [k, prop] : from_props)
    if (props.count(prop) && std::isfinite(props.at(prop))) j[k] = props.at(prop);
  std::map<std::string, long> broken;
  for (const auto& r : results)
    if (r.report.is_object() && r.report.contains(key::bonds_broken))
      for (const auto& [mode, n] : r.report[key::bonds_broken].items()) broken[mode] += n.get<long>();
  j[key::bonds_broken] = broken;
  return j;
}

}  // namespace

bool is_yaml_with_key(const std::string& path, const char* key) {
  std::error_code ec;
  if (!path.ends_with(".yaml") && !path.ends_with(".yml")) return false;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    YAML::Node n = YAML::LoadFile(path);
    return n.IsMap() && n[key].IsDefined();
  } catch (const std::exception&) {
    return false;  // the scenario loader reports the malformed file with its line
  }
}

bool is_suite_file(const std::string& path) { return is_yaml_with_key(path, "suite"); }

void check_suite(const std::string& path, const std::vector<std::string>& sets) {
  build_tests(parse_suite(path, sets));
}

std::string run_suite(const std::string& path, const SuiteOptions& in) {
  const SuiteSpec spec = parse_suite(path, in.sets);
  SuiteOptions opt = in;
  const YAML::Node targets = load_targets(spec.targets);
  std::vector<Scenario> built = build_tests(spec);
  if (opt.out_dir.empty()) opt.out_dir = unused_folder("runs/" + spec.name);  // only once the suite is valid
  make_run_folder(opt.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<TestResult> results = run_tests(spec, built, opt);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::pair<double, double>> peaks;
  const Properties props = properties_of(results, &peaks);

  std::ostringstream md;
  md << "# Suite " << spec.name << ": law `" << spec.law << "`\n\n" << (spec.description.empty() ? "" : spec.description + "\n\n");
  md << table({spec.law}, {props}, targets);
  md << "\nσ_c / σ_t is UCS over the Brazilian strength (as the lab ratio is); φ and c are fitted to the peaks of the "
        "compression tests (σ1 = a + b·σ3, sin φ = (b − 1)/(b + 1)).\n\n| test | law | specimen hash | particles | "
        "wall time [s] | result | flags |\n|---|---|---|---|---|---|---|\n";
  Json json;
  json["suite"] = spec.name;
  json["law"] = spec.law;
  json["properties"] = json_of(props);
  json["wall_seconds"] = total;
  Json& tests = json["tests"] = Json::array();
  bool failed = false;
  for (size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    const std::string hash = json_string(r.report, key::specimen_hash);
    const double n = json_number(r.report, key::particles);
    const std::string particles = std::isfinite(n) ? std::to_string(long(n)) : "";
    md << "| [" << r.name << "](" << r.name << "/report.md) | " << spec.law << " | `" << hash << "` | " << particles << " | "
       << fmt(r.seconds, 3) << " | " << (r.error.empty() ? "ok" : "failed: " + r.error) << " | " << flags_text(r.report) << " |\n";
    tests.push_back({{"name", r.name}, {"folder", r.name}, {"wall_seconds", r.seconds}, {"specimen_hash", hash}, {"ok", r.error.empty()},
                     {"flags", r.report.is_object() && r.report.contains(key::flags) ? r.report[key::flags] : Json::array()}});
    failed = failed || !r.error.empty();
  }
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
  write_json(opt.out_dir + "/suite.json", json);
  write_json(opt.out_dir + "/report.json", suite_report(spec, results, props));
  write_whole(opt.out_dir + "/suite.md", md.str());
  if (failed) throw SimulationError("suite " + spec.name + ": a test failed (see " + opt.out_dir + "/suite.md)");
  return opt.out_dir;
}


}  // namespace rockdem
