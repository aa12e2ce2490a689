#pragma once
// What the calibration's parts share: the parsed file, one evaluation (a parameter vector run for every
// seed), the objective and constraint arithmetic, and the outputs.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "framework/cli/calibrate.hpp"
#include "framework/json.hpp"

namespace rockdem::calibrate {

struct FreeParam {
  std::string key;     // a --set key (contact_law.tensile_strength)
  double lo = 0, hi = 0, start = 0;  // SI
  std::string lo_text, hi_text;      // as written (with units), for validation against the key's table
  std::string key_at, lo_at, hi_at;          // where they were written ("file:line:col: free.0.lo"), for errors
  bool log = false;                  // searched in log space
};

// A figure of the objective: w·((mean − target)/band)², or one-sided below `minimum`.
struct Figure {
  std::string name;
  double weight = 1;
  double target = 0, band = 0;
  bool one_sided = false;  // only a mean below `target` (the minimum) counts
};

// A constraint on the seed mean of a report key or a ratio of two ("sigma_cd/ucs"): min, max or equals.
struct Constraint {
  std::string figure, text;  // text: "sigma_cd/ucs >= 0.7", for tables
  enum Kind { min, max, equals } kind = min;
  double bound = 0;
};

struct Spec {
  std::string name, description, file, suite, targets, algorithm = "cobyla", law_file, law_name;
  std::vector<FreeParam> free;
  std::vector<uint64_t> seeds;
  std::vector<Figure> figures;
  std::vector<Constraint> constraints;
  std::vector<std::string> sets;
  int max_evals = 20;
  double tolerance = 1e-3, penalty = 100;
  std::string command;  // the command that produced it, for result.md and result.yaml
};

// One point: its parameters, each seed's figures, their means and sample standard deviations, the objective
// and the constraints' values (normalised: ≤ 0 is met), and whether its runs were admissible.
struct Evaluation {
  int index = 0;
  std::vector<double> x;                     // SI, in the order of Spec::free
  std::map<std::string, double> mean, sd;    // every figure the suites reported, and every constraint figure
  double objective = 0;                      // the weighted sum of squares (NaN when not computed)
  std::vector<double> g;                     // per constraint; NaN: not measured
  bool runs_ok = true;                       // every seed ran to the end and was admissible
  bool feasible = false;                     // runs_ok, the objective computed, every measured constraint met
  std::string reason;                        // why not feasible
  double wall = 0;
  bool cached = false;                       // read back, not run
};

Spec parse(const std::string& path, const CalibrateOptions& opt);
Spec parse_short(const std::string& suite, const CalibrateOptions& opt);
YAML::Node load_targets_of(const Spec& s);

// Figures of one seed's suite folder: suite.json's properties, then the suite's report.json, then every
// test's report.json (numbers: the first found; booleans, as 1/0: all of them must be true).
std::map<std::string, double> figures_of(const std::string& suite_dir);
// A figure or a ratio of two ("a/b") from one seed's figures: NaN when a key is missing.
double figure_value(const std::map<std::string, double>& figures, const std::string& name);
// The objective's figure from a target of the targets file; false when it has no band.
bool figure_from_target(const YAML::Node& t, Figure& f);

// The objective and constraints from the seeds' figures (each seed's map; a failed seed is left out by the
// caller, who marks the evaluation). Fills mean, sd, objective, g, feasible and reason.
void score(const Spec& s, const std::vector<std::map<std::string, double>>& seeds, Evaluation& e);
// What the optimiser minimises: the objective, plus penalty·Σ max(0, g)² for the bounds-only algorithms.
double merit(const Spec& s, const Evaluation& e, double fallback);

// "1.5e+07" to the last bit: the cache key and the --set text of a parameter.
std::string exact(double v);
std::string cache_key(const std::vector<double>& x);

// Runs (or reads back) every seed of the point into DIR/eval_NNNN/seed_S/ and scores it. With `first_alone`
// and an empty specimen cache, the first seed runs before the others (it builds the specimens they load).
Evaluation evaluate(const Spec& s, const CalibrateOptions& opt, const std::string& dir, int index, const std::vector<double>& x, bool first_alone);

Json to_json(const Evaluation& e);
Evaluation from_json(const Json& j);
// The best feasible point (the lowest objective), or null.
const Evaluation* best_of(const std::vector<Evaluation>& evals);
// One line of calibrate.log and of the progress: the parameters, the objective, the constraints, the time.
std::string summary_line(const Spec& s, const Evaluation& e);
// The outputs, each written whole after every evaluation: calibrate.log, calibrate.csv, state.json (`setup`
// and every evaluation), convergence.svg, and, with `stop` (why the search ended), result.md and result.yaml.
void write_outputs(const Spec& s, const std::string& dir, const Json& setup, const std::vector<Evaluation>& evals, const std::string& stop);

}  // namespace rockdem::calibrate
