// The sweep file: its parameter tables and its parsing into axes, seeds, figures, plot and Slurm settings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>

#include "framework/cli/suite.hpp"
#include "framework/cli/sweep.hpp"
#include "framework/cli/sweep_parts.hpp"
#include "framework/errors.hpp"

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

namespace sweep {

namespace {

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

}  // namespace

bool split_quantity(const std::string& text, double& value, std::string& unit) {
  static const std::regex q(R"(^\s*([-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)\s*(.*?)\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, q)) return false;
  value = std::stod(m[1]);
  unit = m[2];
  return true;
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

}  // namespace sweep

}  // namespace rockdem
