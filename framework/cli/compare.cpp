// `rockdem compare`: a scenario or a suite run once per law on the identical specimen, side by side.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "components/analysis/report_keys.hpp"
#include "framework/cli/suite.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

using namespace suite;
namespace fs = std::filesystem;
namespace key = report_keys;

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
  if (opt.out_dir.empty()) opt.out_dir = unused_folder("runs/compare-" + stem);
  // One specimen cache for all laws: the specimen is built once and every law loads the same file.
  opt.specimen_cache = shared_specimen_cache(opt.out_dir, opt.specimen_cache);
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
    }
    built.push_back(build_tests(specs.back()));
    if (!suite && !built.back()[0].targets_file().empty()) targets = load_targets(built.back()[0].targets_file());
  }
  std::vector<std::vector<TestResult>> per_law;
  std::vector<double> seconds;
  for (size_t k = 0; k < laws.size(); ++k) {
    SuiteOptions lo = opt;
    lo.out_dir = opt.out_dir + "/" + laws[k];
    make_run_folder(lo.out_dir);
    const auto t0 = std::chrono::steady_clock::now();
    per_law.push_back(run_tests(specs[k], built[k], lo));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::vector<Properties> props;
  for (const auto& results : per_law) props.push_back(properties_of(results));
  // A single test that is not the uniaxial one still has figures worth a row: its peak and tensile strength.
  if (!suite)
    for (size_t k = 0; k < laws.size(); ++k) {
      const Json& rep = per_law[k][0].report;
      if (rep.is_object() && !rep.contains(key::ucs) && std::isfinite(json_number(rep, key::young_modulus)))
        props[k]["young_modulus"] = json_number(rep, key::young_modulus);
    }

  std::ostringstream md;
  md << "# Comparison of laws on " << (suite ? "the suite " : "") << "`" << path << "`\n\n" << table(laws, props, targets);
  md << "\n| test |";
  for (const auto& l : laws) md << " " << l << ": specimen hash | " << l << ": wall time [s] | " << l << ": flags |";
  md << " identical specimen |\n|---|";
  for (size_t k = 0; k < laws.size(); ++k) md << "---|---|---|";
  md << "---|\n";
  bool all_identical = true;
  for (size_t t = 0; t < per_law[0].size(); ++t) {
    md << "| " << per_law[0][t].name << " |";
    std::string first;
    bool same = true;
    for (size_t k = 0; k < laws.size(); ++k) {
      const auto& r = per_law[k][t];
      const std::string hash = json_string(r.report, key::specimen_hash);
      if (k == 0) first = hash;
      same = same && !hash.empty() && hash == first;
      md << " `" << hash << "` | " << fmt(r.seconds, 3) << (r.error.empty() ? "" : " (failed: " + r.error + ")") << " | " << flags_text(r.report) << " |";
    }
    all_identical = all_identical && same;
    md << " " << (same ? "yes" : "NO") << " |\n";
  }
  // A single test: every figure its report has, law beside law (the suite table above holds only a suite's).
  std::vector<std::string> figure_keys;
  std::vector<std::map<std::string, double>> figures(laws.size());
  if (!suite) {
    for (size_t k = 0; k < laws.size(); ++k) {
      const Json& rep = per_law[k][0].report;
      if (!rep.is_object()) continue;
      auto add = [&](const std::string& name, const Json& v) {
        if (!v.is_number()) return;
        if (std::find(figure_keys.begin(), figure_keys.end(), name) == figure_keys.end()) figure_keys.push_back(name);
        figures[k][name] = v.get<double>();
      };
      for (const auto& [name, v] : rep.items()) {
        if (v.is_object())
          for (const auto& [sub, w] : v.items()) add(name + "." + sub, w);  // bonds_broken.tension, …
        else add(name, v);
      }
    }
    md << "\n| every figure of the test's report.json (SI) |";
    for (const auto& l : laws) md << " " << l << " |";
    md << "\n|---|";
    for (size_t k = 0; k < laws.size(); ++k) md << "---|";
    md << "\n";
    for (const auto& f : figure_keys) {
      md << "| `" << f << "` |";
      for (size_t k = 0; k < laws.size(); ++k) md << " " << (figures[k].count(f) ? fmt(figures[k][f], 4) : "–") << " |";
      md << "\n";
    }
  }
  md << "\nWall time of each law's runs:";
  for (size_t k = 0; k < laws.size(); ++k) md << " " << laws[k] << " " << fmt(seconds[k], 3) << " s" << (k + 1 < laws.size() ? ";" : ".");
  md << "\n\n![curves](compare.svg)\n\n![crack maps](cracks.svg)\n";
  Json json;
  json["scenario"] = path;
  json["identical_specimens"] = all_identical;
  Json& by_law = json["laws"] = Json::object();
  for (size_t k = 0; k < laws.size(); ++k) {
    by_law[laws[k]] = {{"properties", json_of(props[k])}, {"wall_seconds", seconds[k]}};
    if (!suite) by_law[laws[k]]["figures"] = figures[k];
  }

  // One chart per test with every law's curve; the crack maps of each test in a row, one per law.
  std::vector<svg::Chart> charts;
  for (size_t t = 0; t < per_law[0].size(); ++t) {
    const std::string kind = test_kind(per_law[0][t].report);
    svg::Chart c{per_law[0][t].name, "axial strain [%]", kind == "compression" ? "axial stress [MPa]" : "stress [MPa]", {}, {}};
    // Under compression the lateral and volumetric strains show what the axial curve hides: dilatancy, the
    // crack damage stress at the volumetric reversal, a split specimen's spread.
    svg::Chart sides{per_law[0][t].name + ": lateral and volumetric", "strain [%] (lateral negative: widening)", "axial stress [MPa]", {}, {}};
    for (size_t k = 0; k < laws.size(); ++k) {
      if (!per_law[k][t].error.empty()) continue;
      const CurvePoints cp = read_curve(per_law[k][t].dir);
      c.lines.push_back({laws[k], cp.strain, cp.stress});
      std::vector<double> volumetric(cp.strain.size());
      for (size_t i = 0; i < volumetric.size(); ++i) volumetric[i] = cp.strain[i] + cp.lateral[i];
      // A law's two curves in its colour, the volumetric one dashed.
      sides.lines.push_back({laws[k] + " lateral", cp.lateral, cp.stress, false, int(k), false});
      sides.lines.push_back({laws[k] + " volumetric", volumetric, cp.stress, false, int(k), true});
    }
    charts.push_back(c);
    if (kind == "compression" && !sides.lines.empty()) charts.push_back(sides);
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
  write_json(opt.out_dir + "/compare.json", json);
  write_whole(opt.out_dir + "/compare.md", md.str());
  for (const auto& results : per_law)
    for (const auto& r : results)
      if (!r.error.empty()) throw SimulationError("compare: a run failed (see " + opt.out_dir + "/compare.md)");
  return opt.out_dir;
}

}  // namespace rockdem
