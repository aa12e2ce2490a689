// `rockdem calibrate`: the file, its validation, and the search (NLopt) over the free parameters.
#include "framework/cli/calibrate.hpp"

#include <nlopt.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "framework/cli/calibrate_parts.hpp"
#include "framework/cli/suite.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/locations.hpp"

namespace rockdem {

namespace fs = std::filesystem;

ParamTable calibrate_table() {
  ParamTable t;
  t.string("calibrate", "name (its folder is runs/NAME)");
  t.string("description", "free text").optional();
  t.string("suite", "the suite calibrated, relative to this file");
  t.string("targets", "the lab targets and bands (the suite's targets format), found as a suite's are (default: the suite's)").optional();
  t.block_list("free", "the parameters searched (table calibrate.free)");
  t.string_list("seeds", "a number N (seeds 1..N) or a list of seeds: every point runs the suite once per seed").def_list({"5"});
  t.block_list("figures", "the suite figures of the objective and their weights (table calibrate.figures; default: every figure with a band)").optional();
  t.block_list("constraints", "bounds on seed means of report keys or their ratios (table calibrate.constraints)").optional();
  t.choice("algorithm", {"cobyla", "bobyqa", "neldermead", "sbplx"}, "NLopt's derivative-free local algorithm (LN_*)").def("cobyla");
  t.integer("max_evals", "the most points evaluated").def(int64_t(20)).min(1);
  t.number("tolerance", units::none, "relative tolerance on the (normalised) parameters and on the objective").def(1e-3).above(0).max(1);
  t.number("penalty", units::none, "weight of a squared constraint violation added to the objective (bounds-only algorithms)").def(100.0).above(0);
  t.string_list("set", "overrides for every run, as with --set").def_list({});
  return t;
}

ParamTable calibrate_free_table() {
  ParamTable t;
  t.string("key", "a key any run takes with --set (contact_law.tensile_strength)");
  t.string("lo", "lower bound, with units (20 MPa)");
  t.string("hi", "upper bound, with units");
  t.boolean("log", "search in log space (lo must be > 0)").def(false);
  t.string("start", "the first point (default: the middle of the range, geometric when log)").optional();
  return t;
}

ParamTable calibrate_figure_table() {
  ParamTable t;
  t.string("figure", "a key of the targets file with a band (ucs, young_modulus, ...)");
  t.number("weight", units::none, "its weight w in Σ w·((mean − target)/band)²").def(1.0).min(0);
  return t;
}

ParamTable calibrate_constraint_table() {
  ParamTable t;
  t.string("figure", "a report key or a ratio of two (sigma_cd/ucs, broken_bond_fraction_at_half_peak, admissible)");
  t.string("min", "the seed mean must be at least this (with units if the figure has any)").optional();
  t.string("max", "the seed mean must be at most this").optional();
  t.boolean("equals", "for a true/false key: the value every seed must have").optional();
  return t;
}

bool is_calibrate_file(const std::string& path) { return is_yaml_with_key(path, "calibrate"); }

namespace calibrate {

namespace {

double quantity(const ConfigNode& at, const std::string& text) {
  try {
    bool has_unit = false;
    return units::parse(text, has_unit).value;
  } catch (const std::invalid_argument& e) {
    at.fail("'" + text + "' is not a quantity: " + e.what());
  }
}

void finish_free(FreeParam& f, const ConfigNode& at) {
  if (!(f.lo < f.hi)) at.fail("lo (" + f.lo_text + ") must be below hi (" + f.hi_text + ")");
  if (f.log && !(f.lo > 0)) at.fail("log: true needs lo > 0");
  if (!(f.start >= f.lo && f.start <= f.hi)) f.start = f.log ? std::sqrt(f.lo * f.hi) : 0.5 * (f.lo + f.hi);
}

// The objective's default figures: every target with a band.
void default_figures(Spec& s) {
  const YAML::Node targets = load_targets_of(s);
  if (!targets || !targets.IsMap()) return;
  for (const auto& it : targets) {
    Figure f;
    f.name = it.first.Scalar();
    if (figure_from_target(it.second, f)) s.figures.push_back(f);
  }
}

std::vector<uint64_t> seeds_of(const ConfigNode& at, const std::vector<std::string>& texts, bool count) {
  std::vector<uint64_t> out;
  for (const auto& text : texts) {
    size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || v < 0 || (count && v < 1)) at.fail("'" + text + "' is not a whole number" + (count ? " >= 1" : " >= 0"));
    out.push_back(uint64_t(v));
  }
  if (count && out.size() == 1) {
    const uint64_t n = out[0];
    out.clear();
    for (uint64_t k = 1; k <= n; ++k) out.push_back(k);
  }
  if (out.empty()) at.fail("at least one seed");
  return out;
}

void suite_law(Spec& s) {
  const suite::SuiteSpec suite = suite::parse_suite(s.suite, s.sets);
  s.law_name = suite.law;
  for (const auto& set : s.sets)
    if (set.starts_with("law=")) s.law_name = set.substr(4);
  const fs::path dir = fs::path(suite.tests.at(0).scenario).parent_path();
  s.law_file = (s.law_name.find('/') != std::string::npos || s.law_name.ends_with(".yaml") ? dir / s.law_name : dir / "laws" / (s.law_name + ".yaml")).string();
  if (s.targets.empty()) s.targets = suite.targets;
}

}  // namespace

YAML::Node load_targets_of(const Spec& s) { return suite::load_targets(s.targets); }

Spec parse(const std::string& path, const CalibrateOptions& opt) {
  ConfigNode root = ConfigTree::load_file(path, {});
  Params p = calibrate_table().read(root);
  Spec s;
  s.file = path;
  s.name = p.str("calibrate");
  if (p.has("description")) s.description = p.str("description");
  const fs::path dir = fs::path(path).parent_path();
  s.suite = (dir / p.str("suite")).string();
  if (!is_suite_file(s.suite)) p.node("suite").fail("'" + s.suite + "' is not a suite file (`suite:` at the top)");
  if (p.has("targets")) s.targets = scenario_file_or_fail(p.node("targets"), dir, "targets file");
  s.seeds = seeds_of(p.node("seeds"), p.list("seeds"), p.node("seeds").is_scalar() || !root.has("seeds"));
  if (!opt.seeds.empty()) s.seeds = seeds_of(p.node("seeds"), opt.seeds, opt.seeds.size() == 1);
  s.algorithm = p.str("algorithm");
  s.max_evals = opt.max_evals > 0 ? opt.max_evals : int(p.integer("max_evals"));
  s.tolerance = p.num("tolerance");
  s.penalty = p.num("penalty");
  s.sets = p.list("set");
  for (const auto& c : opt.sets) s.sets.push_back(c);
  ConfigNode fr = root.child("free");
  if (fr.size() == 0) fr.fail("a calibration needs at least one free parameter");
  for (size_t k = 0; k < fr.size(); ++k) {
    Params fp = calibrate_free_table().read(fr.at(k));
    FreeParam f;
    f.key = fp.str("key");
    for (const auto& other : s.free)
      if (other.key == f.key) fp.node("key").fail("'" + f.key + "' is free twice");
    f.lo_text = fp.str("lo"), f.hi_text = fp.str("hi");
    f.lo = quantity(fp.node("lo"), f.lo_text), f.hi = quantity(fp.node("hi"), f.hi_text);
    f.key_at = fp.node("key").where() + ": " + fp.node("key").path();
    f.lo_at = fp.node("lo").where() + ": " + fp.node("lo").path(), f.hi_at = fp.node("hi").where() + ": " + fp.node("hi").path();
    f.log = fp.flag("log");
    f.start = std::nan("");
    if (fp.has("start")) {
      f.start = quantity(fp.node("start"), fp.str("start"));
      if (!(f.start >= f.lo && f.start <= f.hi)) fp.node("start").fail("the start must lie within lo..hi");
    }
    finish_free(f, fr.at(k));
    s.free.push_back(f);
  }
  suite_law(s);
  if (root.has("figures")) {
    const YAML::Node targets = load_targets_of(s);
    ConfigNode fs_ = root.child("figures");
    for (size_t k = 0; k < fs_.size(); ++k) {
      Params fp = calibrate_figure_table().read(fs_.at(k));
      Figure f;
      f.name = fp.str("figure");
      if (!targets || !targets[f.name]) fp.node("figure").fail("'" + f.name + "' is not in the targets file " + s.targets);
      if (!figure_from_target(targets[f.name], f)) fp.node("figure").fail("'" + f.name + "' has no band in " + s.targets + " (tolerance, range or minimum)");
      f.weight = fp.num("weight");
      s.figures.push_back(f);
    }
  } else {
    default_figures(s);
  }
  if (s.figures.empty()) p.node("suite").fail("no figure of the targets file " + s.targets + " has a band: nothing to calibrate to");
  ConfigNode cs = root.child("constraints");
  for (size_t k = 0; root.has("constraints") && k < cs.size(); ++k) {
    Params cp = calibrate_constraint_table().read(cs.at(k));
    Constraint c;
    c.figure = cp.str("figure");
    const int given = int(cp.has("min")) + int(cp.has("max")) + int(cp.has("equals"));
    if (given != 1) cs.at(k).fail("give exactly one of min, max or equals");
    if (cp.has("min")) c.kind = Constraint::min, c.bound = quantity(cp.node("min"), cp.str("min")), c.text = c.figure + " >= " + cp.str("min");
    if (cp.has("max")) c.kind = Constraint::max, c.bound = quantity(cp.node("max"), cp.str("max")), c.text = c.figure + " <= " + cp.str("max");
    if (cp.has("equals")) c.kind = Constraint::equals, c.bound = cp.flag("equals") ? 1 : 0, c.text = c.figure + std::string(" == ") + (cp.flag("equals") ? "true" : "false");
    s.constraints.push_back(c);
  }
  s.command = "rockdem calibrate " + path;
  return s;
}

// `rockdem calibrate SUITE --targets FILE --free key=lo:hi[:log],...`: the file's defaults otherwise.
Spec parse_short(const std::string& suite_path, const CalibrateOptions& opt) {
  auto bad = [](const std::string& m) -> void { throw ConfigError("rockdem calibrate: " + m); };
  Spec s;
  s.file = suite_path;
  s.suite = suite_path;
  s.name = "calibrate_" + fs::path(suite_path).stem().string();
  s.sets = opt.sets;
  s.max_evals = opt.max_evals > 0 ? opt.max_evals : 20;
  if (!opt.targets.empty()) {
    s.targets = opt.targets;
    if (!fs::is_regular_file(s.targets)) bad("--targets: no such file '" + s.targets + "'");
  }
  ConfigNode none = ConfigTree::from_yaml(YAML::Load("{}"), "--free");
  if (opt.free.empty()) bad("--free key=lo:hi is needed (or a calibrate file)");
  for (const auto& text : opt.free) {
    FreeParam f;
    const size_t eq = text.find('=');
    if (eq == std::string::npos) bad("--free " + text + ": expected key=lo:hi or key=lo:hi:log");
    f.key = text.substr(0, eq);
    std::vector<std::string> parts;
    std::istringstream in(text.substr(eq + 1));
    for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
    if (parts.size() < 2 || parts.size() > 3 || (parts.size() == 3 && parts[2] != "log")) bad("--free " + text + ": expected key=lo:hi or key=lo:hi:log");
    f.lo_text = parts[0], f.hi_text = parts[1], f.log = parts.size() == 3;
    f.key_at = f.lo_at = f.hi_at = "rockdem calibrate: --free " + text;
    try {
      bool u = false;
      f.lo = units::parse(f.lo_text, u).value, f.hi = units::parse(f.hi_text, u).value;
    } catch (const std::invalid_argument& e) {
      bad("--free " + text + ": " + e.what());
    }
    if (!(f.lo < f.hi)) bad("--free " + text + ": lo must be below hi");
    if (f.log && !(f.lo > 0)) bad("--free " + text + ": log needs lo > 0");
    f.start = std::nan("");
    finish_free(f, none);
    s.free.push_back(f);
  }
  s.seeds = seeds_of(none, opt.seeds.empty() ? std::vector<std::string>{"5"} : opt.seeds, opt.seeds.size() <= 1);
  suite_law(s);
  default_figures(s);
  if (s.figures.empty()) bad("no figure of the targets file '" + s.targets + "' has a band: give --targets");
  s.command = "rockdem calibrate " + suite_path + (opt.targets.empty() ? "" : " --targets " + opt.targets) + " --free ";
  for (size_t k = 0; k < opt.free.size(); ++k) s.command += (k ? "," : "") + opt.free[k];
  return s;
}

}  // namespace calibrate

namespace {

calibrate::Spec spec_of(const std::string& path, const CalibrateOptions& opt) {
  return is_calibrate_file(path) ? calibrate::parse(path, opt) : calibrate::parse_short(path, opt);
}

// The runs of the start point are valid, and both ends of every range are written in the key's units (the
// key's own table checks them): a typo must not surface after an hour of evaluations. An end whose value the
// runs refuse (out of the key's range, an inadmissible bond set) is not an error: the search counts such points
// infeasible.
void check_runs(const calibrate::Spec& s, bool quiet) {
  auto sets_at = [&](size_t k, const std::string& end) {
    std::vector<std::string> sets = s.sets;
    sets.push_back("seed=" + std::to_string(s.seeds[0]));
    for (size_t j = 0; j < s.free.size(); ++j) sets.push_back(s.free[j].key + "=" + (j == k ? end : calibrate::exact(s.free[j].start)));
    return sets;
  };
  try {
    check_suite(s.suite, sets_at(s.free.size(), ""));
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const auto& f : s.free)
      if (msg.find("--set " + f.key + "=") != std::string::npos) throw ConfigError(f.key_at + ": the runs refuse it: " + msg);
    throw;
  }
  for (size_t k = 0; k < s.free.size(); ++k)
    for (const auto& [text, si, at] : {std::tuple{s.free[k].lo_text, s.free[k].lo, s.free[k].lo_at}, std::tuple{s.free[k].hi_text, s.free[k].hi, s.free[k].hi_at}}) {
      try {
        check_suite(s.suite, sets_at(k, text));
      } catch (const ConfigError& e) {
        try {
          check_suite(s.suite, sets_at(k, calibrate::exact(si)));
        } catch (const ConfigError&) {
          if (!quiet) std::fprintf(stderr, "calibrate %s: note: %s = %s is refused by the runs (%s); such points count as infeasible\n",
                                   s.name.c_str(), s.free[k].key.c_str(), text.c_str(), e.what());
          continue;
        }
        throw ConfigError(at + ": " + e.what());  // the number is fine, its units are not
      }
    }
}

}  // namespace

void check_calibrate(const std::string& path, const CalibrateOptions& opt) { check_runs(spec_of(path, opt), true); }

std::string run_calibrate_spec(const calibrate::Spec& s, const CalibrateOptions& opt);

std::string run_calibrate(const std::string& path, const CalibrateOptions& opt) {
  const calibrate::Spec s = spec_of(path, opt);
  check_runs(s, opt.quiet);
  return run_calibrate_spec(s, opt);
}

}  // namespace rockdem
