// The search: NLopt's local derivative-free algorithms over the free parameters mapped to [0, 1] (linearly or
// in log space), every point evaluated once (state.json caches them by their parameter vector, so a rerun on
// the same folder replays the search without running anything until it reaches new points).
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "framework/cli/calibrate_parts.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"

namespace rockdem {

namespace fs = std::filesystem;
using namespace calibrate;

namespace {

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  return nlopt::LN_COBYLA;
}

std::string stop_text(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return "max_evals reached";
    case nlopt::XTOL_REACHED: return "parameters converged (tolerance)";
    case nlopt::FTOL_REACHED: return "objective converged (tolerance)";
    case nlopt::STOPVAL_REACHED: return "objective reached the stop value";
    case nlopt::SUCCESS: return "converged";
    default: return "stopped (NLopt result " + std::to_string(int(r)) + ")";
  }
}

// What the search must find again in state.json to reuse its evaluations.
Json setup_of(const Spec& s) {
  Json free = Json::array();
  for (const auto& f : s.free) free.push_back({{"key", f.key}, {"lo", f.lo}, {"hi", f.hi}, {"log", f.log}, {"start", f.start}});
  return {{"suite", fs::absolute(s.suite).lexically_normal().string()}, {"free", free}, {"seeds", s.seeds}, {"sets", s.sets}};
}

struct Search {
  const Spec& s;
  const CalibrateOptions& opt;
  std::string dir;
  Json setup;
  std::vector<Evaluation> evals;        // by index
  std::map<std::string, size_t> cache;  // parameter vector → evals
  double worst = 1;                     // the largest objective seen so far in this search's order
  std::set<size_t> announced, warned;           // evaluations whose progress line was printed
  std::exception_ptr failure;
  bool ran = false;                     // a point was run in this process (the specimens are built)

  std::vector<double> physical(const double* u) const {
    std::vector<double> x(s.free.size());
    for (size_t k = 0; k < x.size(); ++k) {
      const FreeParam& f = s.free[k];
      const double t = std::clamp(u[k], 0.0, 1.0);
      x[k] = f.log ? std::exp(std::log(f.lo) + t * (std::log(f.hi) - std::log(f.lo))) : f.lo + t * (f.hi - f.lo);
    }
    return x;
  }

  const Evaluation& at(const double* u) {
    const std::vector<double> x = physical(u);
    const std::string key = cache_key(x);
    if (auto it = cache.find(key); it != cache.end()) {
      if (announced.insert(it->second).second && !opt.quiet)
        std::fprintf(stderr, "calibrate %s: %s (read back from state.json)\n", s.name.c_str(), summary_line(s, evals[it->second]).c_str());
      warn_unmeasured(evals[it->second]);
      return evals[it->second];
    }
    Evaluation e = evaluate(s, opt, dir, int(evals.size()), x, !ran);
    ran = ran || !e.cached;
    e.index = int(evals.size());
    cache[key] = evals.size();
    announced.insert(evals.size());
    evals.push_back(e);
    write_outputs(s, dir, setup, evals, "");
    if (!opt.quiet)
      std::fprintf(stderr, "calibrate %s: %s%s\n", s.name.c_str(), summary_line(s, evals.back()).c_str(), e.cached ? " (read back from its folder)" : "");
    warn_unmeasured(evals.back());
    return evals.back();
  }

  // A constraint on a key no report has (one another part of rockdem has yet to write) is not a failure:
  // it is said once, and the constraint counts as met until a report has the key.
  void warn_unmeasured(const Evaluation& e) {
    if (!e.runs_ok || opt.quiet) return;
    for (size_t c = 0; c < s.constraints.size() && c < e.g.size(); ++c)
      if (!std::isfinite(e.g[c]) && warned.insert(c).second) {
        // The keys of the figure (both of a ratio) that no report has.
        const std::string& f = s.constraints[c].figure;
        std::string missing;
        for (const std::string& part : {f.substr(0, f.find('/')), f.find('/') == std::string::npos ? std::string() : f.substr(f.find('/') + 1)}) {
          const auto it = e.mean.find(part);
          if (!part.empty() && (it == e.mean.end() || !std::isfinite(it->second))) missing += (missing.empty() ? "'" : ", '") + part + "'";
        }
        std::fprintf(stderr, "calibrate %s: warning: constraint `%s` not measured: the suite's reports have no %s; it counts as met\n",
                     s.name.c_str(), s.constraints[c].text.c_str(), missing.empty() ? ("'" + f + "'").c_str() : missing.c_str());
      }
  }

  double objective(const double* u) {
    const Evaluation& e = at(u);
    const double m = merit(s, e, 10 * worst);
    if (e.runs_ok && std::isfinite(e.objective)) worst = std::max(worst, m);
    return m;
  }
};

}  // namespace

std::string run_calibrate_spec(const Spec& s, const CalibrateOptions& opt) {
  const std::string base = "runs/" + s.name;
  const std::string out = !opt.out_dir.empty() ? opt.out_dir : opt.resume ? base : unused_folder(base);
  make_run_folder(out);
  FolderLock lock(out);
  Search search{s, opt, out, setup_of(s), {}, {}, 1, {}, {}, nullptr, false};
  const std::string state_file = out + "/state.json";
  if (fs::is_regular_file(state_file)) {
    const Json state = read_json(state_file);
    if (state.value("setup", Json()) != search.setup)
      throw ConfigError(state_file + ": made by another calibration (its suite, free parameters, seeds or sets differ); give another --out");
    for (const auto& j : state.value("evaluations", Json::array())) {
      Evaluation e = from_json(j);
      e.cached = true;
      e.index = int(search.evals.size());
      search.cache[cache_key(e.x)] = search.evals.size();
      search.evals.push_back(e);
    }
    if (!opt.quiet) std::fprintf(stderr, "calibrate %s: %zu evaluations read back from %s\n", s.name.c_str(), search.evals.size(), state_file.c_str());
  }

  const size_t n = s.free.size();
  nlopt::srand(1);  // the algorithms' few random choices, the same on every rerun
  nlopt::opt o(algorithm_of(s.algorithm), unsigned(n));
  o.set_lower_bounds(std::vector<double>(n, 0.0));
  o.set_upper_bounds(std::vector<double>(n, 1.0));
  o.set_maxeval(s.max_evals);
  o.set_xtol_rel(s.tolerance);
  o.set_ftol_rel(s.tolerance);
  std::vector<double> u(n), step(n, 0.25);
  for (size_t k = 0; k < n; ++k) {
    const FreeParam& f = s.free[k];
    u[k] = f.log ? (std::log(f.start) - std::log(f.lo)) / (std::log(f.hi) - std::log(f.lo)) : (f.start - f.lo) / (f.hi - f.lo);
    step[k] = std::max(0.25 * std::min(1.0, 2 * std::max(u[k], 1 - u[k])), 0.05);
  }
  o.set_initial_step(step);

  // The callbacks may not throw through NLopt's C code: an error stops the search and is thrown after it.
  auto guarded = [&search, &o](auto&& fn) {
    try {
      return fn();
    } catch (...) {
      search.failure = std::current_exception();
      o.force_stop();
      return 0.0;
    }
  };
  using Cb = std::function<double(const double*)>;
  std::vector<Cb> callbacks;
  callbacks.push_back([&](const double* x) { return guarded([&] { return search.objective(x); }); });
  if (s.algorithm == "cobyla") {
    // COBYLA: each constraint as NLopt's inequality g(x) ≤ 0 (a key no report has counts as met), and one
    // more that the runs were admissible and finished.
    for (size_t c = 0; c < s.constraints.size(); ++c)
      callbacks.push_back([&, c](const double* x) {
        return guarded([&] {
          const Evaluation& e = search.at(x);
          return !e.runs_ok ? 1.0 : std::isfinite(e.g[c]) ? e.g[c] : -1.0;
        });
      });
    callbacks.push_back([&](const double* x) { return guarded([&] { return search.at(x).runs_ok && std::isfinite(search.at(x).objective) ? -1.0 : 1.0; }); });
  }
  auto trampoline = [](unsigned, const double* x, double*, void* data) { return (*static_cast<Cb*>(data))(x); };
  o.set_min_objective(trampoline, &callbacks[0]);
  for (size_t k = 1; k < callbacks.size(); ++k) o.add_inequality_constraint(trampoline, &callbacks[k], 0.0);

  std::string stop;
  try {
    double f = 0;
    stop = stop_text(o.optimize(u, f));
  } catch (const nlopt::roundoff_limited&) {
    stop = "stopped: round-off limited";
  } catch (const nlopt::forced_stop&) {
    stop = "stopped";
  } catch (const std::invalid_argument& e) {
    throw ConfigError(s.file + ": algorithm: " + s.algorithm + " cannot search " + std::to_string(n) + " parameter(s): " + e.what());
  }
  if (search.failure) std::rethrow_exception(search.failure);
  write_outputs(s, out, search.setup, search.evals, stop);
  const Evaluation* best = best_of(search.evals);
  if (!opt.quiet) {
    std::fprintf(stderr, "calibrate %s: %s after %zu evaluations; ", s.name.c_str(), stop.c_str(), search.evals.size());
    if (best) std::fprintf(stderr, "best: eval %d, objective %.4g\n", best->index, best->objective);
    else std::fprintf(stderr, "no feasible point\n");
  }
  return out;
}

}  // namespace rockdem
