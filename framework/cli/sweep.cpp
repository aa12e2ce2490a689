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
#include "framework/cli/sweep_parts.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace fs = std::filesystem;

using namespace sweep;

namespace {

std::string text_hash(const std::string& text) { return hex64(fnv1a(text.data(), text.size())); }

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

  std::vector<size_t> to_run;
  for (size_t k = 0; k < points.size(); ++k)
    if (!is_whole(points[k])) to_run.push_back(k);
  if (!opt.quiet)
    std::fprintf(stderr, "sweep %s: %zu points, %zu whole already, %zu to run (%d at once)\n", s.name.c_str(), points.size(),
                 points.size() - to_run.size(), to_run.size(), opt.jobs);
  std::vector<ChildRun> runs;
  for (size_t k : to_run) {
    std::error_code ec;
    fs::remove_all(points[k].dir, ec);  // a failed or stale point starts afresh
    ChildRun c;
    c.args = {"run", s.scenario, "--out", points[k].dir, "--quiet", "--threads", std::to_string(opt.threads), "--specimen-cache",
              shared_specimen_cache(out, opt.specimen_cache)};
    for (const auto& set : points[k].sets) c.args.insert(c.args.end(), {"--set", set});
    c.log = points[k].dir + "/log.txt";
    runs.push_back(c);
  }
  size_t done = 0;
  auto finished = [&](size_t r, const ChildResult& res) {
    const Point& pt = points[to_run[r]];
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
      std::fprintf(stderr, "sweep %s: [%zu/%zu] %s %s in %.1f s\n", s.name.c_str(), done, to_run.size(),
                   fs::path(pt.dir).filename().c_str(), res.exit_code == 0 ? "done" : ("FAILED: " + res.error).c_str(),
                   res.wall_seconds);
  };
  EngineOptions engine;
  engine.kind = opt.engine;
  engine.jobs = opt.jobs;
  engine.quiet = opt.quiet;
  engine.slurm = s.slurm;
  if (!opt.slurm.partition.empty()) engine.slurm.partition = opt.slurm.partition;
  if (!opt.slurm.account.empty()) engine.slurm.account = opt.slurm.account;
  if (!s.slurm_memory_given) engine.slurm.memory_mb = 2 * memory_mb;  // the engine adds its floor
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
      double x0;
      std::string x_unit;
      split_quantity(points[0].values[ix], x0, x_unit);
      svg::Chart ch{f + " against " + s.plot_x + " (mean over the seeds; sweep.md has the spread)",
                    s.plot_x + (x_unit.empty() ? "" : " [" + x_unit + "]"), f + " (SI)", {}, {}, "", {}};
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
