#include "framework/cli/tradeoff.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "components/analysis/report_keys.hpp"
#include "framework/cli/processes.hpp"
#include "framework/cli/statistics.hpp"
#include "framework/cli/suite.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace fs = std::filesystem;
namespace key = report_keys;

ParamTable tradeoff_table() {
  ParamTable t;
  t.string("tradeoff", "name (its folder is runs/NAME)");
  t.string("description", "free text").optional();
  t.string("scenario", "the scenario or suite measured, relative to this file");
  t.string_list("seeds", "every variant runs once per seed (`seed=` of the scenario)").def_list({"1", "2", "3"});
  t.string_list("set", "overrides for every run, as with --set").def_list({});
  t.string_list("reference", "the tight settings the errors are measured from (key=value, as with --set)").def_list({});
  t.block_list("variants", "settings traded for speed, one at a time on top of the reference (table tradeoff.variants)");
  t.number("tolerance", units::none, "the relative error every figure must stay within for a setting to be recommended").def(0.02).above(0).max(1);
  t.string_list("figures", "report figures compared (default: every one the reference reports)").def_list({});
  return t;
}

ParamTable tradeoff_variant_table() {
  ParamTable t;
  t.string("setting", "what is traded (a label: time-step safety factor, loading rate, ...)");
  t.string("key", "the scenario key it sets, as with --set (integration.safety)");
  t.string_list("values", "the values tried, each on top of the reference");
  return t;
}

bool is_tradeoff_file(const std::string& path) { return is_yaml_with_key(path, "tradeoff"); }

namespace {

struct Variant {
  std::string setting, key, value;  // setting "reference" for the reference
  std::vector<std::string> sets;    // on top of the file's `set` and the seed
};

struct Spec {
  std::string name, description, scenario;
  bool suite = false;
  std::vector<uint64_t> seeds;
  std::vector<std::string> sets, reference, figures;
  std::vector<Variant> variants;  // [0] is the reference
  double tolerance = 0.02;
};

// One run: its report and cost.
struct Outcome {
  std::string dir;
  Json report;
  double cpu = 0, wall = 0, steps = 0;
  std::string error;
};

// A variant over every seed, measured against the reference.
struct Row {
  Variant variant;
  double cpu = 0, steps = 0;  // means over seeds
  std::map<std::string, std::pair<double, double>> error;  // figure → (mean relative error, its standard error)
  double max_error = 0;
  // Seeds it would take for two standard errors of the paired difference to fit in the tolerance, on the
  // figure that needs most: below it, "within the tolerance" cannot be told from the seeds' noise.
  double seeds_to_resolve = 0;
  bool ok = true, within = false, resolved = true, pareto = false;
  std::string failure;
  double platen_ratio = std::nan(""), energy_ratio = std::nan(""), inertial = std::nan("");
};

Spec parse(const std::string& path, const std::vector<std::string>& cli_sets) {
  ConfigNode root = ConfigTree::load_file(path, {});
  Params p = tradeoff_table().read(root);
  Spec s;
  s.name = p.str("tradeoff");
  if (p.has("description")) s.description = p.str("description");
  s.scenario = (fs::path(path).parent_path() / p.str("scenario")).string();
  if (!fs::is_regular_file(s.scenario)) p.node("scenario").fail("no such scenario '" + s.scenario + "'");
  s.suite = is_suite_file(s.scenario);
  for (const auto& text : p.list("seeds")) {
    try {
      size_t used = 0;
      const long long v = std::stoll(text, &used);
      if (used != text.size() || v < 0) throw std::invalid_argument(text);
      s.seeds.push_back(uint64_t(v));
    } catch (const std::exception&) {
      p.node("seeds").fail("'" + text + "' is not a whole number >= 0");
    }
  }
  if (s.seeds.empty()) p.node("seeds").fail("at least one seed");
  s.sets = p.list("set");
  for (const auto& c : cli_sets) s.sets.push_back(c);
  s.reference = p.list("reference");
  s.figures = p.list("figures");
  s.tolerance = p.num("tolerance");
  s.variants.push_back({"reference", "", "", s.reference});
  ConfigNode vs = root.child("variants");
  if (vs.size() == 0) vs.fail("a tradeoff needs at least one variant");
  for (size_t k = 0; k < vs.size(); ++k) {
    Params vp = tradeoff_variant_table().read(vs.at(k));
    if (vp.list("values").empty()) vp.node("values").fail("at least one value");
    for (const auto& value : vp.list("values")) {
      Variant v{vp.str("setting"), vp.str("key"), value, s.reference};
      v.sets.push_back(v.key + "=" + value);
      s.variants.push_back(v);
    }
  }
  return s;
}

std::vector<std::string> all_sets(const Spec& s, const Variant& v, uint64_t seed) {
  std::vector<std::string> out = s.sets;
  out.push_back("seed=" + std::to_string(seed));
  out.insert(out.end(), v.sets.begin(), v.sets.end());
  return out;
}

// Steps of a run folder: its log's `done:` line, summed over a suite's tests.
double steps_of(const std::string& dir) {
  double total = 0;
  auto add = [&](const fs::path& log) {
    std::ifstream in(log);
    std::string line;
    while (std::getline(in, line))
      if (line.starts_with("done: ")) total += std::atof(line.c_str() + 6);
  };
  if (fs::is_regular_file(fs::path(dir) / "log.txt")) add(fs::path(dir) / "log.txt");
  else if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory() && fs::is_regular_file(e.path() / "log.txt")) add(e.path() / "log.txt");
  return total;
}

// The report a quasi-static indicator is read from: the run's own, or a suite's uniaxial test.
Json quasi_static_report(const std::string& dir, const Json& report) {
  if (report.contains(key::platen_stress_ratio_at_peak)) return report;
  const std::string uniaxial = dir + "/uniaxial/report.json";
  return fs::is_regular_file(uniaxial) ? read_json(uniaxial) : Json();
}

std::string pct(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", 100 * v);
  return buf;
}

}  // namespace

namespace {

// Every variant built (validated) before any runs: a typo in the last must not cost the others' time.
void check_variants(const Spec& s) {
  for (const Variant& v : s.variants) {
    if (s.suite) check_suite(s.scenario, all_sets(s, v, s.seeds[0]));
    else Scenario::build(ConfigTree::load_file(s.scenario, all_sets(s, v, s.seeds[0])));
  }
}

}  // namespace

void check_tradeoff(const std::string& path, const std::vector<std::string>& sets) { check_variants(parse(path, sets)); }

std::string run_tradeoff(const std::string& path, const TradeoffOptions& opt) {
  Spec s = parse(path, opt.sets);
  check_variants(s);
  const std::string out = opt.out_dir.empty() ? unused_folder("runs/" + s.name) : opt.out_dir;
  fs::create_directories(out + "/runs");

  // Runs [variant][seed], as child processes. The first runs alone: it builds the specimen the others reuse.
  auto run_all = [&](const std::vector<Variant>& variants, const std::string& tag) {
    std::vector<ChildRun> runs;
    std::vector<std::string> dirs;
    for (size_t v = 0; v < variants.size(); ++v)
      for (uint64_t seed : s.seeds) {
        const std::string dir = out + "/runs/" + tag + std::to_string(v) + "-seed" + std::to_string(seed);
        ChildRun c;
        c.args = {"run", s.scenario, "--out", dir, "--quiet", "--threads", std::to_string(opt.threads)};
        c.args.insert(c.args.end(), {"--specimen-cache", shared_specimen_cache(out, opt.specimen_cache)});
        for (const auto& set : all_sets(s, variants[v], seed)) c.args.insert(c.args.end(), {"--set", set});
        c.log = dir + "/log.txt";
        runs.push_back(c);
        dirs.push_back(dir);
      }
    std::vector<Outcome> outcomes(runs.size());
    auto finished = [&](size_t k, const ChildResult& r) {
      Outcome& o = outcomes[k];
      o.dir = dirs[k];
      o.cpu = r.cpu_seconds, o.wall = r.wall_seconds, o.error = r.error;
      const std::string rep = dirs[k] + "/report.json";
      if (o.error.empty()) {
        if (fs::is_regular_file(rep)) o.report = read_json(rep);
        else o.error = "no report.json (the scenario has no report recorder)";
      }
      o.steps = steps_of(dirs[k]);
      if (!opt.quiet) {
        const Variant& v = variants[k / s.seeds.size()];
        std::fprintf(stderr, "tradeoff %s: %s%s%s, seed %llu: %s in %.1f s CPU\n", s.name.c_str(), v.setting.c_str(),
                     v.value.empty() ? "" : " = ", v.value.c_str(), (unsigned long long)s.seeds[k % s.seeds.size()],
                     o.error.empty() ? "done" : ("FAILED: " + o.error).c_str(), o.cpu);
      }
    };
    std::vector<ChildRun> first(runs.begin(), runs.begin() + 1), rest(runs.begin() + 1, runs.end());
    run_children(first, 1, nullptr, finished);
    run_children(rest, opt.jobs, nullptr, [&](size_t k, const ChildResult& r) { finished(k + 1, r); });
    return std::make_pair(outcomes, dirs);
  };

  // Plain variables, not a structured binding: clang 14 (the sanitizer build) does not let lambdas capture one.
  const std::vector<Outcome> outcomes = run_all(s.variants, "v").first;
  const size_t ns = s.seeds.size();
  for (size_t k = 0; k < ns; ++k)
    if (!outcomes[k].error.empty()) throw SimulationError("tradeoff " + s.name + ": the reference failed (seed " + std::to_string(s.seeds[k]) + "): " + outcomes[k].error);
  if (s.figures.empty())
    for (const char* f : {key::young_modulus, key::poisson_ratio, key::ucs, key::sigma_ci, key::sigma_cd, key::tensile_strength,
                          key::direct_tensile_strength, key::friction_angle})
      if (std::isfinite(json_number(outcomes[0].report, f))) s.figures.push_back(f);
  // The reference's mean of each figure and its seed scatter (relative standard deviation).
  std::map<std::string, double> ref_mean, ref_scatter;
  for (const auto& f : s.figures) {
    std::vector<double> v;
    for (size_t k = 0; k < ns; ++k) v.push_back(json_number(outcomes[k].report, f.c_str()));
    ref_mean[f] = mean(v);
    ref_scatter[f] = std::abs(sample_sd(v) / ref_mean[f]);
  }

  auto summarise = [&](const Variant& variant, const std::vector<Outcome>& o, size_t first) {
    Row row;
    row.variant = variant;
    std::vector<double> cpu, steps, platen, energy, inertial;
    for (size_t k = 0; k < ns; ++k) {
      const Outcome& run = o[first + k];
      if (!run.error.empty()) {
        row.ok = false;
        row.failure = run.error;
        continue;
      }
      cpu.push_back(run.cpu), steps.push_back(run.steps);
      const Json qs = quasi_static_report(run.dir, run.report);
      platen.push_back(json_number(qs, key::platen_stress_ratio_at_peak));
      energy.push_back(json_number(qs, key::kinetic_to_strain_energy_at_peak));
      inertial.push_back(json_number(qs, key::inertial_number_at_peak));
    }
    row.cpu = mean(cpu), row.steps = mean(steps);
    row.platen_ratio = mean(platen), row.energy_ratio = mean(energy), row.inertial = mean(inertial);
    if (!row.ok) return row;
    // Paired by seed: the same seed's reference run is the baseline, so the scatter between seeds cancels.
    bool fits = true, outside = false;
    for (const auto& f : s.figures) {
      std::vector<double> e;
      for (size_t k = 0; k < ns; ++k)
        e.push_back((json_number(o[first + k].report, f.c_str()) - json_number(outcomes[k].report, f.c_str())) / std::abs(ref_mean[f]));
      const double m = mean(e), se = sample_sd(e) / std::sqrt(double(ns));
      row.error[f] = {m, se};
      row.max_error = std::max(row.max_error, std::isfinite(m) ? std::abs(m) : 1e300);
      const double sd = sample_sd(e);
      row.seeds_to_resolve = std::max(row.seeds_to_resolve, std::ceil(4 * sd * sd / (s.tolerance * s.tolerance)));
      // Within when the error and two standard errors fit in the tolerance; outside when, two standard errors
      // toward zero, it still does not; else the seeds cannot tell.
      const double a = std::isfinite(m) ? std::abs(m) : 1e300;
      fits = fits && a + 2 * se <= s.tolerance;
      outside = outside || a - 2 * se > s.tolerance;
    }
    row.within = fits;
    row.resolved = fits || outside;
    return row;
  };

  std::vector<Row> rows;
  for (size_t v = 0; v < s.variants.size(); ++v) rows.push_back(summarise(s.variants[v], outcomes, v * ns));
  // The Pareto front: no other variant is both cheaper and more accurate.
  for (Row& a : rows) {
    a.pareto = a.ok;
    for (const Row& b : rows)
      if (&a != &b && b.ok && b.cpu <= a.cpu && b.max_error <= a.max_error && (b.cpu < a.cpu || b.max_error < a.max_error)) a.pareto = false;
  }
  // Recommended: for each setting, its cheapest value within the tolerance that saves at least 5 % of the
  // reference's CPU time (less is within the timing noise) and is not the reference's own value; then all of
  // them together, checked.
  auto reference_value = [&](const std::string& k) {
    for (const auto& r : s.reference)
      if (r.starts_with(k + "=")) return r.substr(k.size() + 1);
    return std::string();
  };
  std::map<std::string, const Row*> best;
  for (const Row& r : rows) {
    if (r.variant.key.empty() || !r.ok || !r.within || r.variant.value == reference_value(r.variant.key)) continue;
    if (!(r.cpu < 0.95 * rows[0].cpu)) continue;
    auto it = best.find(r.variant.key);
    if (it == best.end() || r.cpu < it->second->cpu) best[r.variant.key] = &r;
  }
  Variant combined{"recommended (together)", "", "", s.reference};
  for (const auto& [k, r] : best) {
    combined.sets.push_back(k + "=" + r->variant.value);
    combined.value += (combined.value.empty() ? "" : ", ") + k + "=" + r->variant.value;
  }
  // Beside them the scenario as shipped (none of the reference's settings): what its users get today, and so
  // what the recommendation gains over it.
  const Variant shipped{"as shipped (the scenario's own settings)", "", "", {}};
  std::vector<Variant> last{shipped};
  if (best.size() > 1) last.push_back(combined);
  const std::vector<Outcome> last_runs = run_all(last, "final").first;
  const Row shipped_row = summarise(shipped, last_runs, 0);
  std::optional<Row> together;
  if (best.size() > 1) together = summarise(combined, last_runs, ns);
  auto verdict = [](const Row& r) {
    return std::string(r.within ? "within the tolerance" : r.resolved ? "NOT within the tolerance"
                                                                      : "the seeds cannot tell whether within the tolerance; " +
                                                                            suite::fmt(r.seeds_to_resolve, 4) + " would");
  };

  // The table.
  const Row& ref = rows[0];
  std::ostringstream md;
  md << "# Tradeoff " << s.name << ": `" << fs::path(s.scenario).filename().string() << "`\n\n"
     << (s.description.empty() ? "" : s.description + "\n\n") << "Seeds " << ns << "; reference settings: "
     << (s.reference.empty() ? "the scenario's own" : "`" + [&] {
          std::string t;
          for (const auto& r : s.reference) t += (t.empty() ? "" : "`, `") + r;
          return t;
        }() + "`")
     << ". Errors are relative to the reference's mean, paired by seed (mean ± standard error over the seeds), in %; "
     << "a figure's error below the reference's seed scatter is marked *. Tolerance " << pct(s.tolerance)
     << " %: a value is within it when every error, two standard errors added, fits in it, and outside it when "
     << "one, two standard errors taken off, does not (else the seeds cannot tell; the column gives the seeds that "
     << "would resolve the tolerance).\n\n"
     << "| setting | value | CPU [s] | steps | speed-up |";
  for (const auto& f : s.figures) md << " " << f << " [%] |";
  md << " max error [%] | within " << pct(s.tolerance) << " % | seeds to resolve it | Pareto | top/bottom platen stress | kinetic / strain energy | inertial number |\n|---|---|---|---|---|";
  for (size_t k = 0; k < s.figures.size(); ++k) md << "---|";
  md << "---|---|---|---|---|---|---|\n";
  auto line = [&](const Row& r) {
    md << "| " << r.variant.setting << " | " << (r.variant.value.empty() ? "" : "`" + r.variant.value + "`") << " | "
       << suite::fmt(r.cpu, 3) << " | " << suite::fmt(r.steps, 6) << " | " << suite::fmt(ref.cpu / r.cpu, 3) << " |";
    if (!r.ok) {
      for (size_t k = 0; k < s.figures.size(); ++k) md << " |";
      md << " failed: " << r.failure << " | no | | | | | |\n";
      return;
    }
    for (const auto& f : s.figures) {
      const auto [m, se] = r.error.at(f);
      md << " " << pct(m) << " ± " << pct(se) << (std::abs(m) < ref_scatter[f] ? "*" : "") << " |";
    }
    md << " " << pct(r.max_error) << " | " << (r.within ? "yes" : r.resolved ? "no" : "cannot tell") << " | "
       << suite::fmt(r.seeds_to_resolve, 4) << " | " << (r.pareto ? "yes" : "") << " | "
       << suite::fmt(r.platen_ratio, 3) << " | " << suite::fmt(r.energy_ratio, 3) << " | " << suite::fmt(r.inertial, 3) << " |\n";
  };
  for (const Row& r : rows) line(r);
  line(shipped_row);
  if (together) line(*together);
  md << "\nThe reference's seed scatter (relative standard deviation over the seeds):";
  for (const auto& f : s.figures) md << " " << f << " " << pct(ref_scatter[f]) << " %;";
  md << "\n\n";
  if (shipped_row.ok)
    md << "As shipped: " << suite::fmt(ref.cpu / shipped_row.cpu, 3) << " × faster than the reference, largest error "
       << pct(shipped_row.max_error) << " % (" << verdict(shipped_row) << ").\n\n";
  if (best.empty()) md << "No setting is cheaper than the reference within the tolerance.\n";
  else if (together)
    md << "Recommended for " << pct(s.tolerance) << " %: `" << combined.value << "`: together " << suite::fmt(ref.cpu / together->cpu, 3)
       << " × faster than the reference" << (shipped_row.ok ? " and " + suite::fmt(shipped_row.cpu / together->cpu, 3) + " × faster than as shipped" : "")
       << ", largest error " << pct(together->max_error) << " % (" << verdict(*together) << ").\n";
  else
    md << "Recommended for " << pct(s.tolerance) << " %: `" << combined.value << "` (" << suite::fmt(ref.cpu / best.begin()->second->cpu, 3)
       << " × faster than the reference).\n";
  md << "\n![CPU time against the largest error](tradeoff.svg)\n";

  Json json;
  json["tradeoff"] = s.name;
  json["scenario"] = s.scenario;
  json["seeds"] = s.seeds;
  json["tolerance"] = s.tolerance;
  Json& jrows = json["variants"] = Json::array();
  auto jrow = [&](const Row& r) {
    Json j{{"setting", r.variant.setting}, {"key", r.variant.key}, {"value", r.variant.value}, {"cpu_seconds", r.cpu},
           {"steps", r.steps}, {"ok", r.ok}, {"max_error", r.max_error}, {"within_tolerance", r.within},
           {"resolved", r.resolved}, {"seeds_to_resolve", r.seeds_to_resolve}, {"pareto", r.pareto},
           {"platen_stress_ratio_at_peak", r.platen_ratio}, {"kinetic_to_strain_energy_at_peak", r.energy_ratio},
           {"inertial_number_at_peak", r.inertial}};
    for (const auto& [f, e] : r.error) j["errors"][f] = {{"mean", e.first}, {"standard_error", e.second}};
    return j;
  };
  for (const Row& r : rows) jrows.push_back(jrow(r));
  json["as_shipped"] = jrow(shipped_row);
  if (together) json["recommended"] = jrow(*together);
  Json& scatter = json["reference_seed_scatter"] = Json::object();
  for (const auto& [f, v] : ref_scatter) scatter[f] = v;

  std::ostringstream csv;
  csv.precision(10);
  csv << "setting,key,value,seed,cpu_seconds,wall_seconds,steps,error";
  for (const auto& f : s.figures) csv << "," << f;
  csv << "\n";
  for (size_t k = 0; k < outcomes.size(); ++k) {
    const Variant& v = s.variants[k / ns];
    csv << '"' << v.setting << "\"," << v.key << ",\"" << v.value << "\"," << s.seeds[k % ns] << "," << outcomes[k].cpu << ","
        << outcomes[k].wall << "," << outcomes[k].steps << ",\"" << outcomes[k].error << "\"";
    for (const auto& f : s.figures) csv << "," << json_number(outcomes[k].report, f.c_str());
    csv << "\n";
  }

  // The picture: each setting's values as points of CPU time against the largest error, the front as a line.
  svg::Chart chart{"cost against accuracy", "CPU seconds per run (mean over seeds)", "largest relative error over the figures [%]", {}, {}};
  std::map<std::string, svg::Line> by_setting;
  for (const Row& r : rows) {
    if (!r.ok) continue;
    svg::Line& l = by_setting[r.variant.setting];
    l.name = r.variant.setting, l.markers = true;
    l.x.push_back(r.cpu), l.y.push_back(100 * r.max_error);
  }
  for (auto& [name, l] : by_setting) chart.lines.push_back(l);
  svg::Line front{"Pareto front", {}, {}};
  std::vector<const Row*> on_front;
  for (const Row& r : rows)
    if (r.pareto) on_front.push_back(&r);
  std::sort(on_front.begin(), on_front.end(), [](const Row* a, const Row* b) { return a->cpu < b->cpu; });
  for (const Row* r : on_front) front.x.push_back(r->cpu), front.y.push_back(100 * r->max_error);
  chart.lines.push_back(front);
  if (shipped_row.ok) chart.lines.push_back({"as shipped", {shipped_row.cpu}, {100 * shipped_row.max_error}, true});
  if (together && together->ok) chart.lines.push_back({"recommended, together", {together->cpu}, {100 * together->max_error}, true});
  chart.lines.push_back({"tolerance", {0, ref.cpu}, {100 * s.tolerance, 100 * s.tolerance}});

  write_whole(out + "/tradeoff.csv", csv.str());
  write_json(out + "/tradeoff.json", json);
  write_whole(out + "/tradeoff.svg", svg::document({chart}, 720, 420));
  write_whole(out + "/tradeoff.md", md.str());
  return out;
}

}  // namespace rockdem
