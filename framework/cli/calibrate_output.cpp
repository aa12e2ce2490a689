// The calibration's outputs: calibrate.log, calibrate.csv, state.json, convergence.svg, result.md and
// result.yaml (the best feasible point as a law file).
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "framework/cli/calibrate_parts.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem::calibrate {

namespace fs = std::filesystem;
using suite::fmt;

const Evaluation* best_of(const std::vector<Evaluation>& evals) {
  const Evaluation* best = nullptr;
  for (const auto& e : evals)
    if (e.feasible && (!best || e.objective < best->objective)) best = &e;
  return best;
}

namespace {

// A constraint's state at a point: binding within 5 % of its bound.
std::string constraint_state(double g) {
  if (!std::isfinite(g)) return "not measured";
  if (g > 1e-12) return "violated";
  return g > -0.05 ? "binding" : "met";
}

}  // namespace

std::string summary_line(const Spec& s, const Evaluation& e) {
  std::ostringstream l;
  char head[32];
  std::snprintf(head, sizeof head, "eval %04d", e.index);
  l << head;
  for (size_t k = 0; k < s.free.size(); ++k) l << " " << s.free[k].key << "=" << fmt(e.x[k], 6);
  l << " objective=" << fmt(e.objective, 5) << (e.feasible ? " feasible" : " infeasible");
  for (size_t c = 0; c < s.constraints.size(); ++c) {
    const double g = c < e.g.size() ? e.g[c] : std::nan("");
    const auto it = e.mean.find(s.constraints[c].figure);
    l << " [" << s.constraints[c].text << ": " << (std::isfinite(g) ? fmt(it == e.mean.end() ? std::nan("") : it->second, 4) + " " + constraint_state(g) : "not measured") << "]";
  }
  if (!e.reason.empty()) l << " (" << e.reason << ")";
  l << " wall=" << fmt(e.wall, 3) << "s";
  return l.str();
}

namespace {

std::string csv_text(const std::string& t) {
  std::string out = "\"";
  for (char c : t) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv(const Spec& s, const std::vector<Evaluation>& evals) {
  std::set<std::string> names;
  for (const auto& e : evals)
    for (const auto& [k, v] : e.mean) names.insert(k);
  std::ostringstream c;
  c.precision(10);
  c << "eval";
  for (const auto& f : s.free) c << "," << f.key;
  c << ",objective,feasible,runs_ok";
  for (const auto& con : s.constraints) c << "," << csv_text(con.text + " (g)");
  c << ",wall_seconds,reason";
  for (const auto& n : names) c << "," << n << "_mean," << n << "_sd";
  c << "\n";
  for (const auto& e : evals) {
    c << e.index;
    for (double x : e.x) c << "," << x;
    c << "," << e.objective << "," << (e.feasible ? 1 : 0) << "," << (e.runs_ok ? 1 : 0);
    for (size_t k = 0; k < s.constraints.size(); ++k) c << "," << (k < e.g.size() ? e.g[k] : std::nan(""));
    c << "," << e.wall << "," << csv_text(e.reason);
    for (const auto& n : names) {
      const auto m = e.mean.find(n), d = e.sd.find(n);
      c << "," << (m == e.mean.end() ? std::nan("") : m->second) << "," << (d == e.sd.end() ? std::nan("") : d->second);
    }
    c << "\n";
  }
  return c.str();
}

std::string convergence(const std::vector<Evaluation>& evals) {
  svg::Line feasible{"objective (feasible)", {}, {}, true}, infeasible{"objective (infeasible)", {}, {}, true}, best{"best feasible so far", {}, {}};
  double b = std::nan("");
  for (const auto& e : evals) {
    if (!std::isfinite(e.objective)) continue;
    const double y = std::log10(std::max(e.objective, 1e-12));
    (e.feasible ? feasible : infeasible).x.push_back(e.index), (e.feasible ? feasible : infeasible).y.push_back(y);
    if (e.feasible && !(e.objective >= b)) b = e.objective;
    if (std::isfinite(b)) best.x.push_back(e.index), best.y.push_back(std::log10(std::max(b, 1e-12)));
  }
  svg::Chart chart{"calibration: objective per evaluation", "evaluation", "log10 objective Σ w·((mean − target)/band)²", {feasible, infeasible, best}, {}, "", {}};
  return svg::document({chart}, 720, 380);
}

// The law file of the best point: the suite's law file with the free contact-law keys replaced.
std::string law_yaml(const Spec& s, const Evaluation& best) {
  YAML::Node law;
  try {
    law = YAML::LoadFile(s.law_file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(s.law_file + ": cannot read the law file: " + e.msg);
  }
  std::vector<std::string> elsewhere;
  for (size_t k = 0; k < s.free.size(); ++k) {
    const std::string& key = s.free[k].key;
    const size_t dot = key.find('.');
    const std::string block = key.substr(0, dot);
    if (dot != std::string::npos && (block == "contact_law" || block == "wall_contact_law" || block == "group_contact_law") &&
        key.find('.', dot + 1) == std::string::npos && law[block].IsMap()) {
      law[block][key.substr(dot + 1)] = exact(best.x[k]);
    } else {
      elsewhere.push_back(key + "=" + exact(best.x[k]));
    }
  }
  law["description"] = s.law_name + " calibrated by `" + s.command + "` (eval " + std::to_string(best.index) + ", objective " + fmt(best.objective, 4) + ")";
  std::ostringstream y;
  y << "# Made by: " << s.command << "\n# from the law file " << s.law_file << ": the best feasible point (eval " << best.index
    << ", objective " << fmt(best.objective, 5) << ", seeds";
  for (uint64_t seed : s.seeds) y << " " << seed;
  y << "). Values in SI.\n";
  for (const auto& e : elsewhere) y << "# not a law key; run with --set " << e << "\n";
  YAML::Emitter em;
  em << law;
  y << em.c_str() << "\n";
  return y.str();
}

std::string upper(std::string t) {
  for (char& c : t) c = char(std::toupper(static_cast<unsigned char>(c)));
  return t;
}

std::string result_md(const Spec& s, const std::vector<Evaluation>& evals, const std::string& stop, const std::string& law) {
  const Evaluation* best = best_of(evals);
  std::ostringstream md;
  md << "# Calibration " << s.name << "\n\n" << (s.description.empty() ? "" : s.description + "\n\n") << "Command: `" << s.command
     << "`. Suite `" << s.suite << "`, law `" << s.law_name << "`, targets `" << s.targets << "`, seeds";
  for (uint64_t seed : s.seeds) md << " " << seed;
  md << "; algorithm " << s.algorithm << " (NLopt LN_" << upper(s.algorithm) << "), " << evals.size() << " evaluations: " << stop << ".\n\n"
     << "Objective: Σ w·((mean − target)/band)² over the figures below (seed means). Constraints: "
     << (s.algorithm == "cobyla" ? "COBYLA's own inequality constraints" : "a penalty of " + fmt(s.penalty) + "·g² for a violation g (relative to the bound)")
     << "; a point whose runs were refused (exit 2: an inadmissible parameter set) or failed is infeasible.\n\n";
  if (!best) {
    // The point nearest to feasible: the smallest sum of violations among points whose runs finished.
    auto violation = [](const Evaluation& e) {
      double v = 0;
      for (double g : e.g) v += std::isfinite(g) && g > 0 ? g : 0;
      return v;
    };
    for (const auto& e : evals)
      if (e.runs_ok && std::isfinite(e.objective) && (!best || violation(e) < violation(*best) || (violation(e) == violation(*best) && e.objective < best->objective)))
        best = &e;
    md << "**No feasible point was found** (every evaluation is in calibrate.csv).\n\n";
    if (!best) return md.str();
    md << "## The least infeasible point: eval " << best->index << ", objective " << fmt(best->objective, 5) << " (" << best->reason << ")\n\n";
  } else {
    md << "## Best feasible point: eval " << best->index << ", objective " << fmt(best->objective, 5) << "\n\n";
  }
  md << "| parameter | value | lo | hi | log |\n|---|---|---|---|---|\n";
  for (size_t k = 0; k < s.free.size(); ++k)
    md << "| " << s.free[k].key << " | " << fmt(best->x[k], 6) << " | " << s.free[k].lo_text << " | " << s.free[k].hi_text << " | "
       << (s.free[k].log ? "yes" : "no") << " |\n";
  md << "\n| figure | mean ± sd (" << s.seeds.size() << " seeds) | target | band | (mean − target)/band | weight |\n|---|---|---|---|---|---|\n";
  for (const auto& f : s.figures) {
    const double m = best->mean.at(f.name), sd = best->sd.count(f.name) ? best->sd.at(f.name) : std::nan("");
    md << "| " << f.name << " | " << fmt(m, 5) << " ± " << fmt(sd, 3) << " | " << (f.one_sided ? "≥ " : "") << fmt(f.target, 5) << " | "
       << fmt(f.band, 4) << " | " << fmt((m - f.target) / f.band, 3) << " | " << fmt(f.weight) << " |\n";
  }
  if (!s.constraints.empty()) {
    md << "\n| constraint | mean ± sd | g (≤ 0 is met) | at this point |\n|---|---|---|---|\n";
    for (size_t c = 0; c < s.constraints.size(); ++c) {
      const auto& con = s.constraints[c];
      const double g = c < best->g.size() ? best->g[c] : std::nan("");
      md << "| `" << con.text << "` | " << fmt(best->mean.at(con.figure), 4) << " ± " << fmt(best->sd.at(con.figure), 3) << " | " << fmt(g, 3)
         << " | " << constraint_state(g) << (constraint_state(g) == "not measured" ? " (no report has the key)" : "") << " |\n";
    }
    md << "\nBinding: within 5 % of its bound.\n";
  }
  if (law.empty()) return md.str();
  md << "\n## Law file\n\n`result.yaml`, to load with `law: " << "PATH/result.yaml` (or `--set law=PATH/result.yaml`):\n\n```yaml\n" << law << "```\n";
  return md.str();
}

}  // namespace

void write_outputs(const Spec& s, const std::string& dir, const Json& setup, const std::vector<Evaluation>& evals, const std::string& stop) {
  std::string log = "# " + s.command + "\n";
  for (const auto& e : evals) log += summary_line(s, e) + "\n";
  write_whole(dir + "/calibrate.log", log);
  write_whole(dir + "/calibrate.csv", csv(s, evals));
  Json state{{"calibrate", s.name}, {"setup", setup}, {"stop", stop}};
  Json& list = state["evaluations"] = Json::array();
  for (const auto& e : evals) list.push_back(to_json(e));
  const Evaluation* best = best_of(evals);
  state["best"] = best ? Json(best->index) : Json();
  write_json(dir + "/state.json", state);
  write_whole(dir + "/convergence.svg", convergence(evals));
  if (stop.empty()) return;
  const std::string law = best ? law_yaml(s, *best) : "";
  if (best) write_whole(dir + "/result.yaml", law);
  write_whole(dir + "/result.md", result_md(s, evals, stop, law));
}

}  // namespace rockdem::calibrate
