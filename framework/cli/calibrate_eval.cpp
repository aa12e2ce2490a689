// One point of a calibration: the suite run for every seed (child processes), or read back from its folder;
// the figures' seed means and standard deviations; the objective and the constraints.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <set>

#include "framework/cli/calibrate_parts.hpp"
#include "framework/cli/engine.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"

namespace rockdem::calibrate {

namespace fs = std::filesystem;

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string cache_key(const std::vector<double>& x) {
  std::string k;
  for (double v : x) k.append(k.empty() ? "" : ",").append(exact(v));  // not "," + …: GCC 12's -Wrestrict
  return k;
}

namespace {

// Numbers: the first found wins; booleans (1/0): every report that has the key must say true. A nested
// object's members are named with dots (bonds_broken.shear); lists are left out.
void add_figures(std::map<std::string, double>& out, const Json& j, const std::string& prefix = "") {
  if (!j.is_object()) return;
  for (const auto& [name, v] : j.items()) {
    const std::string k = prefix + name;
    if (v.is_object()) {
      add_figures(out, v, k + ".");
    } else if (v.is_boolean()) {
      const double b = v.get<bool>() ? 1 : 0;
      out[k] = out.count(k) ? std::min(out[k], b) : b;
    } else if (v.is_number() && !out.count(k)) {
      out[k] = v.get<double>();
    }
  }
}

Json read_if(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? read_json(p.string()) : Json();
}

double num(const Json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

}  // namespace

std::map<std::string, double> figures_of(const std::string& dir) {
  std::map<std::string, double> out;
  const Json suite = read_if(fs::path(dir) / "suite.json");
  if (suite.is_object() && suite.contains("properties")) add_figures(out, suite["properties"]);
  add_figures(out, read_if(fs::path(dir) / "report.json"));
  if (suite.is_object() && suite.contains("tests"))
    for (const auto& t : suite["tests"]) add_figures(out, read_if(fs::path(dir) / t.value("folder", "") / "report.json"));
  return out;
}

double figure_value(const std::map<std::string, double>& f, const std::string& name) {
  auto get = [&](const std::string& k) {
    auto it = f.find(k);
    return it == f.end() ? std::nan("") : it->second;
  };
  const size_t slash = name.find('/');
  if (slash == std::string::npos) return get(name);
  return get(name.substr(0, slash)) / get(name.substr(slash + 1));
}

bool figure_from_target(const YAML::Node& t, Figure& f) {
  if (!t || !t.IsMap()) return false;
  const bool has_value = t["value"] && t["value"].IsScalar();
  const double value = has_value ? t["value"].as<double>() : std::nan("");
  if (t["range"] && t["range"].IsSequence() && t["range"].size() == 2) {
    const double a = t["range"][0].as<double>(), b = t["range"][1].as<double>();
    f.target = has_value ? value : 0.5 * (a + b);
    f.band = 0.5 * (b - a);
  } else if (t["tolerance"] && has_value) {
    const bool relative = !t["relative"] || t["relative"].as<bool>();
    f.target = value;
    f.band = relative ? t["tolerance"].as<double>() * std::abs(value) : t["tolerance"].as<double>();
  } else if (t["minimum"]) {
    f.target = t["minimum"].as<double>();
    f.band = has_value && value != f.target ? std::abs(value - f.target) : std::abs(f.target);
    f.one_sided = true;
  } else {
    return false;
  }
  return f.band > 0 && std::isfinite(f.band);
}

// A seed whose Brazilian disc did not split through its centre has no Brazilian strength (suite_parts.hpp); a
// calibration's best point once had one such seed's 2.6 MPa, from a disc that lost one bond under a jaw.
namespace {
bool invalid_brazilian(const std::map<std::string, double>& seed, const std::string& name) {
  return name == "brazilian_strength" && suite::brazilian_failed_off_centre(seed);
}
}  // namespace

void score(const Spec& s, const std::vector<std::map<std::string, double>>& seeds, Evaluation& e) {
  std::set<std::string> names;
  for (const auto& m : seeds)
    for (const auto& [k, v] : m) names.insert(k);
  for (const auto& f : s.figures) names.insert(f.name);
  for (const auto& c : s.constraints) names.insert(c.figure);
  for (const auto& name : names) {
    std::vector<double> v;
    for (const auto& m : seeds)
      if (const double x = figure_value(m, name); std::isfinite(x) && !invalid_brazilian(m, name)) v.push_back(x);
    double mean = std::nan(""), sd = std::nan("");
    if (!v.empty()) {
      mean = 0;
      for (double x : v) mean += x;
      mean /= double(v.size());
      sd = 0;
      for (double x : v) sd += (x - mean) * (x - mean);
      sd = v.size() > 1 ? std::sqrt(sd / double(v.size() - 1)) : std::nan("");  // none from one seed
    }
    e.mean[name] = mean, e.sd[name] = sd;
    // An objective figure must be measured in every seed: a mean over the seeds that happened to report it
    // would not be the same estimate from point to point.
    for (const auto& f : s.figures)
      if (f.name == name && v.size() != seeds.size() && e.reason.empty()) e.reason = "figure " + name + " not measured in every seed";
  }
  e.objective = std::nan("");
  if (e.runs_ok && e.reason.empty() && !seeds.empty()) {
    e.objective = 0;
    for (const auto& f : s.figures) {
      const double d = (e.mean[f.name] - f.target) / f.band;
      e.objective += f.one_sided && d >= 0 ? 0 : f.weight * d * d;
    }
  }
  e.g.clear();
  bool met = true;
  for (const auto& c : s.constraints) {
    const double m = e.mean[c.figure], scale = c.bound != 0 ? std::abs(c.bound) : 1;
    double g = std::nan("");
    if (std::isfinite(m)) {
      if (c.kind == Constraint::min) g = (c.bound - m) / scale;
      else if (c.kind == Constraint::max) g = (m - c.bound) / scale;
      else g = c.bound > 0.5 ? 1 - m : m;
    }
    e.g.push_back(g);
    if (std::isfinite(g) && g > 1e-12) met = false;
  }
  e.feasible = e.runs_ok && std::isfinite(e.objective) && met;
  if (e.reason.empty() && !met) e.reason = "a constraint is not met";
}

double merit(const Spec& s, const Evaluation& e, double fallback) {
  if (!e.runs_ok || !std::isfinite(e.objective)) return fallback;
  double m = e.objective;
  if (s.algorithm != "cobyla")
    for (double g : e.g)
      if (std::isfinite(g) && g > 0) m += s.penalty * g * g;
  return m;
}

namespace {

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

Json params_json(const Spec& s, const std::vector<double>& x) {
  Json j = Json::object();
  for (size_t k = 0; k < s.free.size(); ++k) j["x"][s.free[k].key] = exact(x[k]);
  j["seeds"] = s.seeds;
  j["sets"] = s.sets;
  return j;
}

}  // namespace

Evaluation evaluate(const Spec& s, const CalibrateOptions& opt, const std::string& dir, int index, const std::vector<double>& x, bool first_alone) {
  char name[32];
  std::snprintf(name, sizeof name, "eval_%04d", index);
  const fs::path edir = fs::path(dir) / name;
  const Json params = params_json(s, x);
  // A folder of another point (a search that went elsewhere after a change) is not this point's.
  const Json old = read_if(edir / "params.json");
  if (!old.is_null() && old != params) fs::remove_all(edir);
  if (const Json done = read_if(edir / "evaluation.json"); done.is_object() && !old.is_null()) {
    Evaluation e = from_json(done);
    e.cached = true;
    return e;
  }
  fs::create_directories(edir);
  write_json((edir / "params.json").string(), params);

  const auto t0 = std::chrono::steady_clock::now();
  const std::string cache = shared_specimen_cache(dir, opt.specimen_cache);
  std::vector<ChildRun> runs;
  std::vector<size_t> which;  // seed index of each run
  for (size_t k = 0; k < s.seeds.size(); ++k) {
    const std::string seed = std::to_string(s.seeds[k]);
    const fs::path sd = edir / ("seed_" + seed);
    const Json status = read_if(edir / ("seed_" + seed + ".json"));
    if (status.is_object() && (status.value("exit", -1) != 0 || fs::is_regular_file(sd / "suite.md"))) continue;  // done
    fs::remove_all(sd);
    ChildRun c;
    c.args = {"run", s.suite, "--out", sd.string(), "--quiet", "--threads", std::to_string(opt.threads), "--specimen-cache", cache,
              "--set", "seed=" + seed};
    for (const auto& set : s.sets) c.args.insert(c.args.end(), {"--set", set});
    for (size_t j = 0; j < s.free.size(); ++j) c.args.insert(c.args.end(), {"--set", s.free[j].key + "=" + exact(x[j])});
    c.output = c.log = (edir / ("seed_" + seed + ".stderr")).string();
    runs.push_back(c);
    which.push_back(k);
  }
  auto finished = [&](size_t r, const ChildResult& c) {
    const std::string seed = std::to_string(s.seeds[which[r]]);
    const std::string why = c.exit_code == 0 ? "" : last_line(runs[r].output);
    write_json((edir / ("seed_" + seed + ".json")).string(), Json{{"exit", c.exit_code}, {"error", why.empty() ? c.error : why}, {"wall_seconds", c.wall_seconds}});
  };
  // The jobs not taken by seeds go to the tests of each suite (one seed left to run: its tests two at once).
  const size_t at_once = std::max<size_t>(1, std::min<size_t>(size_t(std::max(opt.jobs, 1)), runs.size()));
  for (auto& c : runs) c.args.insert(c.args.end(), {"--jobs", std::to_string(std::max<size_t>(1, size_t(std::max(opt.jobs, 1)) / at_once))});
  // The first run of a calibration runs alone: it builds the specimens every other run loads from the cache.
  std::error_code ec;
  const bool first = first_alone && (!fs::is_directory(cache, ec) || fs::is_empty(cache, ec));
  const size_t alone = first && !runs.empty() ? 1 : 0;
  std::vector<ChildRun> head(runs.begin(), runs.begin() + long(alone)), rest(runs.begin() + long(alone), runs.end());
  EngineOptions engine;
  engine.kind = opt.engine;
  engine.jobs = opt.jobs;
  engine.slurm = opt.slurm;
  engine.quiet = true;
  engine.work_dir = (edir / "slurm").string();
  EngineOptions first_engine = engine;
  first_engine.jobs = 1;
  first_engine.work_dir += "/first";
  run_batch(head, first_engine, finished);
  run_batch(rest, engine, [&](size_t r, const ChildResult& c) { finished(r + alone, c); });

  Evaluation e;
  e.index = index;
  e.x = x;
  std::vector<std::map<std::string, double>> figures;
  for (uint64_t seed : s.seeds) {
    const std::string tag = std::to_string(seed);
    const Json status = read_if(edir / ("seed_" + tag + ".json"));
    const int code = status.is_object() ? status.value("exit", -1) : -1;
    if (code != 0) {
      e.runs_ok = false;
      if (e.reason.empty())
        e.reason = std::string(code == 2 ? "refused (exit 2)" : "failed") + " at seed " + tag + ": " + (status.is_object() ? status.value("error", "") : "");
      continue;
    }
    figures.push_back(figures_of((edir / ("seed_" + tag)).string()));
  }
  score(s, figures, e);
  e.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_json((edir / "evaluation.json").string(), to_json(e));
  return e;
}

Json to_json(const Evaluation& e) {
  Json j{{"index", e.index}, {"x", e.x}, {"objective", e.objective}, {"feasible", e.feasible}, {"runs_ok", e.runs_ok},
         {"reason", e.reason}, {"wall_seconds", e.wall}};
  Json& g = j["constraints"] = Json::array();
  for (double v : e.g) g.push_back(v);  // NaN (not measured) is written as null
  Json& mean = j["mean"] = Json::object();
  Json& sd = j["sd"] = Json::object();
  for (const auto& [k, v] : e.mean) mean[k] = v;
  for (const auto& [k, v] : e.sd) sd[k] = v;
  return j;
}

Evaluation from_json(const Json& j) {
  Evaluation e;
  e.index = j.value("index", 0);
  for (const auto& v : j.at("x")) e.x.push_back(num(v));
  e.objective = num(j.value("objective", Json()));
  e.feasible = j.value("feasible", false);
  e.runs_ok = j.value("runs_ok", false);
  e.reason = j.value("reason", "");
  e.wall = num(j.value("wall_seconds", Json()));
  // Named copies: iterating items() of the temporary value() returns would read freed memory.
  const Json g = j.value("constraints", Json::array()), mean = j.value("mean", Json::object()), sd = j.value("sd", Json::object());
  for (const auto& v : g) e.g.push_back(num(v));
  for (const auto& [k, v] : mean.items()) e.mean[k] = num(v);
  for (const auto& [k, v] : sd.items()) e.sd[k] = num(v);
  return e;
}

}  // namespace rockdem::calibrate
