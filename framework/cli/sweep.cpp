#include "framework/cli/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "framework/cli/engine.hpp"
#include "framework/cli/statistics.hpp"
#include "framework/cli/suite.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace fs = std::filesystem;

ParamTable sweep_table() {
  ParamTable t;
  t.string("sweep", "name (its folder is runs/NAME, where a second run resumes)");
  t.string("description", "free text").optional();
  t.string("scenario", "the scenario or suite swept, relative to this file");
  t.string_list("set", "overrides for every point, as with --set").def_list({});
  t.block_list("axes", "the keys swept and their values (table sweep.axes)");
  t.choice("combine", {"product", "zip"}, "every combination of the axes' values, or their k-th values together").def("product");
  t.string_list("seeds", "every point runs once per seed (`seed=` of the scenario)").def_list({"1"});
  t.string_list("figures", "report.json keys tabled (default: every number of the first whole report)").def_list({});
  t.block("plot", "a figure against an axis (table sweep.plot)").optional();
  t.block("slurm", "how the tasks are submitted with --engine slurm (table sweep.slurm)").optional();
  return t;
}

ParamTable sweep_slurm_table() {
  ParamTable t;
  t.string("partition", "sbatch --partition (default: the cluster's; --partition on the command line wins)").optional();
  t.string("account", "sbatch --account (--account on the command line wins)").optional();
  t.string("time", "time limit per task, as sbatch --time takes it").def("01:00:00");
  t.number("memory", units::none, "memory per task in MB (default: twice the scenario's estimate, at least 512)").optional().above(0);
  t.string_list("options", "more sbatch options, each as written after sbatch (--qos=short)").def_list({});
  return t;
}

ParamTable sweep_axis_table() {
  ParamTable t;
  t.string("key", "the scenario key, as with --set (vars.angle, law, contact_law.friction)");
  t.string_list("values", "the values, as written after --set key=").optional();
  t.string("from", "a range instead of values: first value, with its unit (0 deg)").optional();
  t.string("to", "last value, same unit").optional();
  t.string("step", "step, same unit").optional();
  return t;
}

ParamTable sweep_plot_table() {
  ParamTable t;
  t.string("x", "the axis key on the horizontal axis (its values must be numbers, units allowed)");
  t.string_list("y", "the figures plotted, one chart each (mean over the seeds)");
  t.string("by", "an axis key: one line per value of it").optional();
  return t;
}

bool is_sweep_file(const std::string& path) { return is_yaml_with_key(path, "sweep"); }

namespace {

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Point {
  std::vector<std::string> values;  // one per axis
  uint64_t seed = 1;
  std::string dir;
  std::vector<std::string> sets;
  std::string config_hash;  // of the point's resolved scenario: an edited scenario is not whole any more
};

struct Spec {
  std::string name, description, scenario;
  std::vector<std::string> sets, figures;
  std::vector<Axis> axes;
  bool zip = false;
  std::vector<uint64_t> seeds;
  std::string plot_x, plot_by;
  std::vector<std::string> plot_y;
  std::optional<ConfigNode> axes_node;  // where a point that does not build is blamed
  SlurmSettings slurm;
  bool slurm_memory_given = false;
};

// FNV-1a of a text, as 16 hex digits.
std::string text_hash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

// Builds a point's scenario (nothing runs), notes the hash of its resolved configuration and returns its memory
// estimate (bytes); a mistake is blamed on the sweep's axes, with the point named.
double check_point(const Spec& s, Point& pt) {
  try {
    // A suite's point is the whole suite: its report.json holds the suite's figures (φ, σ_c/σ_t, …).
    if (is_suite_file(s.scenario)) {
      check_suite(s.scenario, pt.sets);
      std::ifstream in(s.scenario);
      std::stringstream text;
      text << in.rdbuf();
      pt.config_hash = text_hash(text.str());
      return 0;
    }
    const Scenario sc = Scenario::build(ConfigTree::load_file(s.scenario, pt.sets));
    pt.config_hash = text_hash(sc.resolved_yaml());
    return sc.memory_estimate();
  } catch (const ConfigError& e) {
    std::string sets;
    for (size_t k = s.sets.size(); k < pt.sets.size(); ++k) sets += (sets.empty() ? "" : " ") + pt.sets[k];
    s.axes_node->fail("the point " + sets + " does not build: " + e.what());
  }
}

// "15 deg" → (15, " deg"): the number and the unit text after it.
bool split_quantity(const std::string& text, double& value, std::string& unit) {
  static const std::regex q(R"(^\s*([-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)\s*(.*?)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, q)) return false;
  value = std::stod(m[1]);
  unit = m[2];
  return true;
}

std::vector<std::string> range_values(const Params& p) {
  double from, to, step;
  std::string u_from, u_to, u_step;
  if (!split_quantity(p.str("from"), from, u_from)) p.node("from").fail("'" + p.str("from") + "' is not a number with a unit");
  if (!split_quantity(p.str("to"), to, u_to)) p.node("to").fail("'" + p.str("to") + "' is not a number with a unit");
  if (!split_quantity(p.str("step"), step, u_step)) p.node("step").fail("'" + p.str("step") + "' is not a number with a unit");
  if (u_to != u_from || u_step != u_from) p.node("step").fail("from, to and step need the same unit ('" + u_from + "')");
  if (!(step > 0) || !(to >= from)) p.node("step").fail("a range needs to ≥ from and a step above 0");
  const double count = std::floor((to - from) / step + 1e-9);
  if (count > 10000) p.node("step").fail("more than 10,000 values");
  std::vector<std::string> out;
  for (int k = 0; k <= int(count); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", from + k * step);
    out.push_back(std::string(buf) + (u_from.empty() ? "" : " " + u_from));
  }
  return out;
}

Spec parse(const std::string& path, const std::vector<std::string>& cli_sets) {
  ConfigNode root = ConfigTree::load_file(path, {});
  Params p = sweep_table().read(root);
  Spec s;
  s.name = p.str("sweep");
  if (s.name.empty() || s.name.find('/') != std::string::npos) p.node("sweep").fail("a name without '/'");
  if (p.has("description")) s.description = p.str("description");
  s.scenario = (fs::path(path).parent_path() / p.str("scenario")).string();
  if (!fs::is_regular_file(s.scenario)) p.node("scenario").fail("no such scenario '" + s.scenario + "'");
  s.sets = p.list("set");
  for (const auto& c : cli_sets) s.sets.push_back(c);
  s.figures = p.list("figures");
  s.zip = p.str("combine") == "zip";
  for (const auto& text : p.list("seeds")) {
    size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(text, &used);
    } catch (const std::exception&) {
    }
    if (v < 0 || used != text.size()) p.node("seeds").fail("'" + text + "' is not a whole number >= 0");
    if (std::find(s.seeds.begin(), s.seeds.end(), uint64_t(v)) != s.seeds.end()) p.node("seeds").fail("seed " + text + " is listed twice");
    s.seeds.push_back(uint64_t(v));
  }
  if (s.seeds.empty()) p.node("seeds").fail("at least one seed");
  ConfigNode axes = root.child("axes");
  s.axes_node = axes;
  if (axes.size() == 0) axes.fail("a sweep needs at least one axis");
  std::set<std::string> keys;
  for (size_t k = 0; k < axes.size(); ++k) {
    Params ap = sweep_axis_table().read(axes.at(k));
    Axis a{ap.str("key"), {}};
    if (!keys.insert(a.key).second) ap.node("key").fail("the key '" + a.key + "' is swept twice");
    if (a.key == "seed") ap.node("key").fail("seeds have their own list (seeds:)");
    const bool range = ap.has("from") || ap.has("to") || ap.has("step");
    if (range == ap.has("values")) ap.block().fail("give either values or from, to and step");
    if (range && !(ap.has("from") && ap.has("to") && ap.has("step"))) ap.block().fail("a range needs from, to and step");
    a.values = range ? range_values(ap) : ap.list("values");
    if (a.values.empty()) ap.node("values").fail("at least one value");
    if (s.zip && !s.axes.empty() && a.values.size() != s.axes[0].values.size())
      ap.node(range ? "step" : "values").fail("combine: zip needs as many values on every axis (" +
                                              std::to_string(s.axes[0].values.size()) + " on the first)");
    s.axes.push_back(a);
  }
  if (root.child("slurm").defined()) {
    Params sp = sweep_slurm_table().read(root.child("slurm"));
    if (sp.has("partition")) s.slurm.partition = sp.str("partition");
    if (sp.has("account")) s.slurm.account = sp.str("account");
    s.slurm.time = sp.str("time");
    if (sp.has("memory")) s.slurm.memory_mb = sp.num("memory"), s.slurm_memory_given = true;
    s.slurm.options = sp.list("options");
  }
  if (root.child("plot").defined()) {
    Params pp = sweep_plot_table().read(root.child("plot"));
    s.plot_x = pp.str("x");
    s.plot_y = pp.list("y");
    if (pp.has("by")) s.plot_by = pp.str("by");
    if (!keys.count(s.plot_x)) pp.node("x").fail("'" + s.plot_x + "' is not an axis of the sweep");
    if (!s.plot_by.empty() && !keys.count(s.plot_by)) pp.node("by").fail("'" + s.plot_by + "' is not an axis of the sweep");
    if (s.plot_y.empty()) pp.node("y").fail("at least one figure");
    if (!s.figures.empty())
      for (const auto& y : s.plot_y)
        if (std::find(s.figures.begin(), s.figures.end(), y) == s.figures.end())
          pp.node("y").fail("'" + y + "' is not one of the sweep's figures");
    const Axis& ax = *std::find_if(s.axes.begin(), s.axes.end(), [&](const Axis& a) { return a.key == s.plot_x; });
    for (const auto& v : ax.values) {
      double x;
      std::string unit;
      if (!split_quantity(v, x, unit)) pp.node("x").fail("the value '" + v + "' of " + s.plot_x + " is not a number");
    }
  }
  return s;
}

// Every combination (or the zip) of the axes' values, each at every seed.
std::vector<Point> points_of(const Spec& s, const std::string& out) {
  std::vector<std::vector<std::string>> combos;
  if (s.zip) {
    for (size_t k = 0; k < s.axes[0].values.size(); ++k) {
      std::vector<std::string> c;
      for (const Axis& a : s.axes) c.push_back(a.values[k]);
      combos.push_back(c);
    }
  } else {
    combos.push_back({});
    for (const Axis& a : s.axes) {
      std::vector<std::vector<std::string>> next;
      for (const auto& c : combos)
        for (const auto& v : a.values) {
          auto d = c;
          d.push_back(v);
          next.push_back(d);
        }
      combos = next;
    }
  }
  std::vector<Point> points;
  for (size_t k = 0; k < combos.size(); ++k)
    for (uint64_t seed : s.seeds) {
      Point pt;
      pt.values = combos[k];
      pt.seed = seed;
      char name[64];
      std::snprintf(name, sizeof name, "p%03zu-seed%llu", k + 1, (unsigned long long)seed);
      pt.dir = out + "/points/" + name;
      pt.sets = s.sets;
      pt.sets.push_back("seed=" + std::to_string(seed));
      for (size_t a = 0; a < s.axes.size(); ++a) pt.sets.push_back(s.axes[a].key + "=" + pt.values[a]);
      points.push_back(pt);
    }
  return points;
}

// A point is whole when it ran to the end with these very settings (point.json says so) and left its report.
bool is_whole(const Point& pt) {
  const std::string marker = pt.dir + "/point.json";
  if (!fs::is_regular_file(marker) || !fs::is_regular_file(pt.dir + "/report.json")) return false;
  try {
    const Json j = read_json(marker);
    return j.value("exit_code", -1) == 0 && j.value("sets", std::vector<std::string>{}) == pt.sets &&
           j.value("config_hash", std::string()) == pt.config_hash;
  } catch (const ConfigError&) {
    return false;
  }
}

// Full precision for the tables a program reads, four digits for the one a reader reads.
std::string num(double v, bool short_form = false) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, short_form ? "%.4g" : "%.10g", v);
  return buf;
}

}  // namespace

void check_sweep(const std::string& path, const std::vector<std::string>& sets) {
  const Spec s = parse(path, sets);
  for (Point& pt : points_of(s, "check")) check_point(s, pt);
}

std::string run_sweep(const std::string& path, const SweepOptions& opt) {
  const Spec s = parse(path, opt.sets);
  const std::string out = opt.out_dir.empty() ? "runs/" + s.name : opt.out_dir;
  std::vector<Point> points = points_of(s, out);
  // Every point's settings are checked before anything runs: a typo in the last value fails now, not in an hour.
  double memory_mb = 0;
  for (Point& pt : points) memory_mb = std::max(memory_mb, check_point(s, pt) / 1e6);
  fs::create_directories(out + "/points");

  std::vector<size_t> todo;
  for (size_t k = 0; k < points.size(); ++k)
    if (!is_whole(points[k])) todo.push_back(k);
  if (!opt.quiet)
    std::fprintf(stderr, "sweep %s: %zu points, %zu whole already, %zu to run (%d at once)\n", s.name.c_str(), points.size(),
                 points.size() - todo.size(), todo.size(), opt.jobs);
  std::vector<ChildRun> runs;
  for (size_t k : todo) {
    std::error_code ec;
    fs::remove_all(points[k].dir, ec);  // a failed or stale point starts afresh
    ChildRun c;
    c.args = {"run", s.scenario, "--out", points[k].dir, "--quiet", "--specimen-cache", out};
    for (const auto& set : points[k].sets) c.args.insert(c.args.end(), {"--set", set});
    c.log = points[k].dir + "/log.txt";
    runs.push_back(c);
  }
  size_t done = 0;
  auto finished = [&](size_t r, const ChildResult& res) {
    const Point& pt = points[todo[r]];
    Json j;
    j["sets"] = pt.sets;
    j["config_hash"] = pt.config_hash;
    j["exit_code"] = res.exit_code;
    j["wall_seconds"] = res.wall_seconds;
    j["cpu_seconds"] = res.cpu_seconds;
    j["error"] = res.error;
    fs::create_directories(pt.dir);
    write_json(pt.dir + "/point.json", j);
    ++done;
    if (!opt.quiet)
      std::fprintf(stderr, "sweep %s: [%zu/%zu] %s %s in %.1f s\n", s.name.c_str(), done, todo.size(),
                   fs::path(pt.dir).filename().c_str(), res.exit_code == 0 ? "done" : ("FAILED: " + res.error).c_str(),
                   res.wall_seconds);
  };
  EngineOptions engine;
  engine.kind = opt.engine;
  engine.jobs = opt.jobs;
  engine.quiet = opt.quiet;
  engine.slurm = s.slurm;
  if (!opt.partition.empty()) engine.slurm.partition = opt.partition;
  if (!opt.account.empty()) engine.slurm.account = opt.account;
  if (!s.slurm_memory_given) engine.slurm.memory_mb = std::max(512.0, 2 * memory_mb);
  engine.work_dir = out + "/slurm";
  // The first point runs alone: it builds the specimen the others reuse from the cache.
  if (!runs.empty()) {
    std::vector<ChildRun> first(runs.begin(), runs.begin() + 1), rest(runs.begin() + 1, runs.end());
    EngineOptions one = engine;
    one.work_dir += "/first";
    run_batch(first, one, finished);
    run_batch(rest, engine, [&](size_t k, const ChildResult& r) { finished(k + 1, r); });
  }

  // Gather every point.
  std::vector<Json> reports(points.size());
  std::vector<Json> status(points.size());
  for (size_t k = 0; k < points.size(); ++k) {
    if (fs::is_regular_file(points[k].dir + "/point.json")) status[k] = read_json(points[k].dir + "/point.json");
    if (status[k].value("exit_code", -1) == 0 && fs::is_regular_file(points[k].dir + "/report.json"))
      reports[k] = read_json(points[k].dir + "/report.json");
  }
  std::vector<std::string> figures = s.figures;
  if (figures.empty())
    for (const Json& r : reports)
      if (r.is_object()) {
        for (const auto& [key, value] : r.items())
          if (value.is_number()) figures.push_back(key);
        break;
      }
  auto figure = [&](size_t k, const std::string& f) {
    const Json& r = reports[k];
    return r.is_object() && r.contains(f) && r[f].is_number() ? r[f].get<double>() : std::nan("");
  };
  // A figure that is a word (a crack type, a coalescence category): tabled as such, and counted over the seeds.
  auto word = [&](size_t k, const std::string& f) {
    const Json& r = reports[k];
    return r.is_object() && r.contains(f) && r[f].is_string() ? r[f].get<std::string>() : std::string();
  };
  auto csv_cell = [&](size_t k, const std::string& f) {
    const std::string w = word(k, f);
    return w.empty() ? num(figure(k, f)) : "\"" + w + "\"";
  };

  // Timings apart from the figures, so that the same points give the same sweep.csv wherever they ran.
  std::ostringstream csv, timing;
  timing << "point,wall_seconds,cpu_seconds\n";
  csv << "point,seed";
  for (const Axis& a : s.axes) csv << ',' << a.key;
  csv << ",exit_code";
  for (const auto& f : figures) csv << ',' << f;
  csv << '\n';
  for (size_t k = 0; k < points.size(); ++k) {
    csv << fs::path(points[k].dir).filename().string() << ',' << points[k].seed;
    for (const auto& v : points[k].values) csv << ',' << v;
    csv << ',' << status[k].value("exit_code", -1);
    timing << fs::path(points[k].dir).filename().string() << ',' << num(json_number(status[k], "wall_seconds")) << ','
           << num(json_number(status[k], "cpu_seconds")) << '\n';
    for (const auto& f : figures) csv << ',' << csv_cell(k, f);
    csv << '\n';
  }

  // Per combination of the axes: mean and spread over its seeds.
  const size_t ns = s.seeds.size(), combos = points.size() / ns;
  Json summary = Json::array();
  std::ostringstream md;
  md << "# Sweep " << s.name << "\n\n" << (s.description.empty() ? "" : s.description + "\n\n") << "Scenario `"
     << s.scenario << "`, " << combos << " points × " << ns << " seeds. Each cell: mean ± sd over the seeds that ran (n).\n\n|";
  for (const Axis& a : s.axes) md << ' ' << a.key << " |";
  md << " n |";
  for (const auto& f : figures) md << ' ' << f << " |";
  md << "\n|";
  for (size_t k = 0; k < s.axes.size() + 1 + figures.size(); ++k) md << "---|";
  md << '\n';
  std::vector<std::string> failures;
  for (size_t c = 0; c < combos; ++c) {
    Json row;
    md << '|';
    for (size_t a = 0; a < s.axes.size(); ++a) {
      md << ' ' << points[c * ns].values[a] << " |";
      row[s.axes[a].key] = points[c * ns].values[a];
    }
    size_t ok = 0;
    for (size_t k = c * ns; k < (c + 1) * ns; ++k) {
      if (reports[k].is_object()) ++ok;
      else failures.push_back(fs::path(points[k].dir).filename().string() + ": " + status[k].value("error", std::string("did not run")) +
                              " (log: " + points[k].dir + "/log.txt)");
    }
    md << ' ' << ok << " |";
    row["runs"] = ok;
    for (const auto& f : figures) {
      std::map<std::string, size_t> words;
      for (size_t k = c * ns; k < (c + 1) * ns; ++k)
        if (!word(k, f).empty()) ++words[word(k, f)];
      if (!words.empty()) {
        std::string cell;
        for (const auto& [w, n] : words) cell += (cell.empty() ? "" : "; ") + w + " ×" + std::to_string(n);
        row[f] = {{"values", words}};
        md << ' ' << cell << " |";
        continue;
      }
      std::vector<double> v;
      for (size_t k = c * ns; k < (c + 1) * ns; ++k)
        if (std::isfinite(figure(k, f))) v.push_back(figure(k, f));
      const double m = mean(v), sd = v.size() >= 2 ? sample_sd(v) : std::nan("");
      row[f] = {{"mean", std::isfinite(m) ? Json(m) : Json(nullptr)}, {"sd", std::isfinite(sd) ? Json(sd) : Json(nullptr)}, {"n", v.size()}};
      md << ' ' << (v.empty() ? "–" : num(m, true) + (std::isfinite(sd) ? " ± " + num(sd, true) : "") + (v.size() < ok ? " (" + std::to_string(v.size()) + ")" : ""))
         << " |";
    }
    md << '\n';
    summary.push_back(row);
  }
  if (!failures.empty()) {
    md << "\n## Failed points (run `rockdem sweep` again to re-run them)\n\n";
    for (const auto& f : failures) md << "- " << f << '\n';
  }

  std::vector<svg::Chart> charts;
  if (!s.plot_x.empty()) {
    const size_t ix = size_t(std::find_if(s.axes.begin(), s.axes.end(), [&](const Axis& a) { return a.key == s.plot_x; }) - s.axes.begin());
    const size_t iby = s.plot_by.empty() ? s.axes.size()
                                         : size_t(std::find_if(s.axes.begin(), s.axes.end(), [&](const Axis& a) { return a.key == s.plot_by; }) - s.axes.begin());
    for (const auto& f : s.plot_y) {
      svg::Chart ch{f + " against " + s.plot_x + " (mean over the seeds; sweep.md has the spread)", s.plot_x, f, {}, {}, "", {}};
      std::map<std::string, size_t> line_of;
      for (size_t c = 0; c < combos; ++c) {
        const std::string by = iby < s.axes.size() ? points[c * ns].values[iby] : f;
        if (!line_of.count(by)) {
          line_of[by] = ch.lines.size();
          ch.lines.push_back({by, {}, {}});
        }
        const Json& cell = summary[c][f];
        if (!cell.is_object() || !cell.contains("mean") || cell["mean"].is_null()) continue;  // a word, or no value
        double x;
        std::string unit;
        split_quantity(points[c * ns].values[ix], x, unit);
        svg::Line& l = ch.lines[line_of[by]];
        l.x.push_back(x);
        l.y.push_back(cell["mean"].get<double>());
      }
      charts.push_back(ch);
    }
  }

  write_whole(out + "/sweep.csv", csv.str());
  write_whole(out + "/timing.csv", timing.str());
  write_whole(out + "/sweep.md", md.str() + (charts.empty() ? "" : "\n![the plot](sweep.svg)\n"));
  write_json(out + "/sweep.json", {{"sweep", s.name}, {"scenario", s.scenario}, {"seeds", s.seeds}, {"figures", figures}, {"points", summary}});
  if (!charts.empty()) write_whole(out + "/sweep.svg", svg::document(charts, 720, 360));
  if (!failures.empty())
    throw SimulationError("sweep " + s.name + ": " + std::to_string(failures.size()) + " of " + std::to_string(points.size()) +
                          " runs failed, the first " + failures.front() + "; " + out +
                          "/sweep.md lists them all; run the sweep again to re-run only them");
  return out;
}

}  // namespace rockdem
