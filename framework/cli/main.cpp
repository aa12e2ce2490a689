// rockdem command line: run, check, list, bench. Exit status 0 success, 1 the simulation failed, 2 bad input.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/cli/arguments.hpp"
#include "framework/cli/calibrate.hpp"
#include "framework/cli/contact_test.hpp"
#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/locations.hpp"
#include "framework/lua_sandbox.hpp"
#include "framework/scenario.hpp"
#include "framework/cli/suite.hpp"
#include "framework/cli/sweep.hpp"
#include "framework/cli/tradeoff.hpp"

using namespace rockdem;

namespace {


void print_table(const std::string& title, const std::string& summary, const ParamTable& t) {
  std::cout << "### " << title << "\n";
  if (!summary.empty()) std::cout << summary << "\n";
  std::cout << "\n" << t.markdown() << "\n";
}

int cmd_list(const std::string& kind) {
  const Catalog& c = Catalog::get();
  bool any = false;
  auto want = [&](const char* k) {
    bool w = kind.empty() || kind == k;
    any = any || w;
    return w;
  };
  if (want("scenario")) {
    print_table("scenario (top level)", "", scenario_table());
    print_table("material", "", material_table());
    print_table("integration", "", integration_table());
    print_table("neighbor", "", neighbor_table());
    print_table("phase", "", phase_table());
    print_table("phase.stop", "", StopRule::table());
    print_table("phase.lua", "a Lua script driving the phase", lua_phase_table());
  }
  auto list = [&](const char* k, const auto& reg, const char* selector) {
    if (!want(k)) return;
    for (const auto& e : reg.entries)
      print_table(std::string(k) + " `" + e.name + "` (" + selector + ": " + e.name + ")", e.summary, e.table);
  };
  list("packer", c.packers, "packer");
  list("contact_law", c.contact_laws, "name");
  if (want("controller"))
    for (const auto& e : c.controllers.entries) {
      print_table("controller `" + e.name + "` (kind: " + e.name + ")", e.summary, e.table);
      if (!e.info.settings.specs().empty())
        print_table("controller `" + e.name + "`: settings a phase script may change",
                    "run.set(\"" + e.name + "\", setting, value [, walls]) in a Lua phase script", e.info.settings);
    }
  list("recorder", c.recorders, "kind");
  list("modifier", c.modifiers, "kind");
  if (want("sweep")) {
    print_table("sweep", "a sweep file (rockdem sweep FILE): a scenario over a table of values of its keys, and seeds", sweep_table());
    print_table("sweep.axes", "one key swept: a list of values, or a range", sweep_axis_table());
    print_table("sweep.plot", "a figure against an axis", sweep_plot_table());
    print_table("sweep.slurm", "sbatch settings for --engine slurm", sweep_slurm_table());
  }
  if (want("tradeoff")) {
    print_table("tradeoff", "a tradeoff file (rockdem tradeoff FILE): settings traded for speed, against a reference", tradeoff_table());
    print_table("tradeoff.variants", "one setting and the values tried", tradeoff_variant_table());
  }
  if (want("calibrate")) {
    print_table("calibrate", "a calibrate file (rockdem calibrate FILE): free parameters of a suite fitted to lab targets", calibrate_table());
    print_table("calibrate.free", "one parameter searched", calibrate_free_table());
    print_table("calibrate.figures", "one figure of the objective", calibrate_figure_table());
    print_table("calibrate.constraints", "one constraint on a seed mean (exactly one of min, max, equals)", calibrate_constraint_table());
  }
  if (want("suite")) {
    print_table("suite", "a suite file (rockdem run SUITE): tests of one law, tabled beside lab targets", suite_table());
    print_table("suite.tests", "one test of a suite", suite_test_table());
  }
  if (want("contact_test")) {
    print_table("contact_test", "the two-particle contact test (rockdem contact)", contact_test_table());
    print_table("contact_test.path", "one leg of the path: displacement increments over `steps`, or a normal force reached and then held", contact_leg_table());
  }
  if (!any) bad_usage("list", "unknown kind '" + kind + "'");
  return 0;
}

std::string default_bench() { return (data_dir() / "scenarios" / "bench" / "granular_10k.yaml").string(); }

int cmd_bench(const Args& a) {
  std::string path = a.scenario.empty() ? default_bench() : a.scenario;
  Scenario sc = Scenario::build(ConfigTree::load_file(path, a.sets, a.unsafe_lua), a.unsafe_lua);
  RunOptions opt;
  opt.quiet = a.json || a.quiet;
  opt.threads = a.threads;
  RunResult r = sc.run(opt);
  const double us = r.phase_seconds * 1e6 / (double(r.particles) * double(r.phase_steps));
  // Per contact-step: the forces stage alone, per candidate pair evaluated (touching or within the skin).
  const double ns_contact = r.stages[1].seconds * 1e9 / double(std::max<uint64_t>(r.pair_steps, 1));
  if (a.json) {
    Json j;
    j["scenario"] = sc.name();
    j["particles"] = r.particles;
    j["contacts"] = r.contacts;
    j["steps"] = r.phase_steps;
    j["wall_seconds"] = r.phase_seconds;
    j["us_per_particle_step"] = us;
    j["ns_per_contact_step"] = ns_contact;
    j["threads"] = a.threads;
    j["bytes_per_contact"] = sc.simulation().contacts->bytes_per_contact();
    j["bytes_per_disc"] = Particles::bytes_per_disc;
    for (const auto& st : r.stages) j[std::string("seconds_") + st.name] = st.seconds;
    j["seconds_script"] = r.script_seconds;
    j["kinetic_energy"] = r.final.kinetic_energy;
    j["coordination"] = r.final.coordination;
    j["bonds_intact"] = r.final.bonds_intact;
    j["bonds_broken"] = r.final.bonds_broken;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("scenario            %s\nparticles           %zu\ncontacts            %zu\nsteps               %llu\n"
                "wall seconds        %.3f\nus per particle-step %.4f\nns per contact-step %.2f (forces stage, per candidate pair)\nthreads             %d\n",
                sc.name().c_str(), r.particles, r.contacts, (unsigned long long)r.phase_steps, r.phase_seconds, us,
                ns_contact, a.threads);
    for (const auto& st : r.stages)
      std::printf("  stage %-12s %.3f s (%.1f %%)\n", st.name, st.seconds, 100 * st.seconds / r.phase_seconds);
    std::printf("bytes per contact   %zu (pair and law state)\nbytes per disc      %zu\n",
                sc.simulation().contacts->bytes_per_contact(), Particles::bytes_per_disc);
    if (r.script_seconds > 0)
      std::printf("  scripts            %.3f s (%.2f %%)\n", r.script_seconds, 100 * r.script_seconds / r.phase_seconds);
    // The physics of the final state, so a speed figure can be checked against the peer's result.
    std::printf("kinetic energy      %.6g J\ncoordination        %.4f (particle and wall contacts per particle)\n",
                r.final.kinetic_energy, r.final.coordination);
    if (r.final.bonds_intact + r.final.bonds_broken > 0)
      std::printf("bonds               %zu intact, %zu broken\n", r.final.bonds_intact, r.final.bonds_broken);
  }
  return 0;
}

int cmd_contact(const Args& a) {
  if (a.scenario.empty()) bad_usage(a.command, "contact needs a contact-test file");
  ContactTest ct = ContactTest::build(ConfigTree::load_file(a.scenario, a.sets));
  const std::string dir = a.out.empty() ? unused_folder("runs/" + ct.name()) : a.out;
  auto runs = ct.run();
  ct.write(dir, runs);
  for (const auto& r : runs) {
    if (r.broke)
      std::printf("%s: broke in %s at step %llu (Fn %.6g N, Fs %.6g N, M %.6g N*m)\n", r.label.c_str(),
                  break_mode_name(r.event.mode), (unsigned long long)r.event.step, r.event.fn, r.event.fs, r.event.moment);
    else
      std::printf("%s: no break\n", r.label.c_str());
  }
  std::printf("results: %s (contact.csv, contact.svg, events.csv, summary.json)\n", dir.c_str());
  return 0;
}

// The engine the command line names, for any command's options that have `engine` and `slurm`.
template <class Options>
void engine_from(const Args& a, Options& o) {
  o.engine = a.engine;
  o.slurm.partition = a.partition;
  o.slurm.account = a.account;
}

SuiteOptions suite_options(const Args& a) {
  SuiteOptions o;
  o.out_dir = a.out;
  o.sets = a.sets;
  o.threads = a.threads;
  o.jobs = a.jobs;
  o.quiet = a.quiet;
  o.specimen_cache = a.specimen_cache;
  engine_from(a, o);
  return o;
}

CalibrateOptions calibrate_options(const Args& a) {
  CalibrateOptions o;
  o.out_dir = a.out;
  o.sets = a.sets;
  engine_from(a, o);
  o.jobs = a.jobs;
  o.quiet = a.quiet;
  o.threads = a.threads;
  o.specimen_cache = a.specimen_cache;
  o.resume = a.resume;
  o.max_evals = a.max_evals;
  o.targets = a.targets;
  o.free = a.free;
  o.seeds = a.seeds;
  return o;
}

int cmd_compare(const Args& a) {
  if (a.scenario.empty()) bad_usage(a.command, "compare needs a scenario or suite file");
  if (a.laws.size() < 2) bad_usage(a.command, "compare needs --laws with at least two law names, e.g. --laws jiang_bond,parallel_bond");
  const std::string dir = run_compare(a.scenario, a.laws, suite_options(a));
  std::fprintf(stderr, "comparison: %s (compare.md, compare.json, compare.svg, cracks.svg)\n", dir.c_str());
  return 0;
}

int cmd_run(const Args& a) {
  if (a.scenario.empty()) bad_usage(a.command, "run needs a scenario file");
  if (is_tradeoff_file(a.scenario)) bad_usage(a.command, a.scenario + " is a tradeoff file: run it with `rockdem tradeoff " + a.scenario + "`");
  if (is_sweep_file(a.scenario)) bad_usage(a.command, a.scenario + " is a sweep file: run it with `rockdem sweep " + a.scenario + "`");
  if (is_calibrate_file(a.scenario)) bad_usage(a.command, a.scenario + " is a calibrate file: run it with `rockdem calibrate " + a.scenario + "`");
  if (is_suite_file(a.scenario)) {
    const std::string dir = run_suite(a.scenario, suite_options(a));
    std::fprintf(stderr, "suite folder: %s (suite.md, suite.json, suite.svg; one folder per test)\n", dir.c_str());
    return 0;
  }
  if (a.engine != "local") bad_usage(a.command, "--engine " + a.engine + " sends the tests of a suite to the cluster; a single scenario runs here");
  Scenario sc = Scenario::build(ConfigTree::load_file(a.scenario, a.sets, a.unsafe_lua), a.unsafe_lua);
  RunOptions opt;
  opt.quiet = a.quiet;
  opt.threads = a.threads;
  opt.specimen_cache = a.specimen_cache;
  opt.out_dir = a.out.empty() ? unused_folder("runs/" + sc.name()) : a.out;
  RunResult r = sc.run(opt);
  if (!a.quiet)
    std::fprintf(stderr, "run folder: %s (%llu steps, %.1f s)\n", r.run_dir.c_str(),
                 (unsigned long long)r.phase_steps, r.phase_seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a = parse_args(argc, argv);
  try {
    if (a.command == "run") return cmd_run(a);
    if (a.command == "check") {
      if (a.scenario.empty()) bad_usage(a.command, "check needs a scenario file");
      if (is_tradeoff_file(a.scenario)) check_tradeoff(a.scenario, a.sets);
      else if (is_sweep_file(a.scenario)) check_sweep(a.scenario, a.sets);
      else if (is_calibrate_file(a.scenario)) check_calibrate(a.scenario, calibrate_options(a));
      else if (is_suite_file(a.scenario)) check_suite(a.scenario, a.sets);
      else Scenario::build(ConfigTree::load_file(a.scenario, a.sets, a.unsafe_lua), a.unsafe_lua);
      std::printf("%s: ok\n", a.scenario.c_str());
      return 0;
    }
    if (a.command == "list") return cmd_list(a.scenario);
    if (a.command == "contact") return cmd_contact(a);
    if (a.command == "resume") {
      if (a.scenario.empty()) bad_usage(a.command, "resume needs a run folder");
      const std::string dir = a.scenario;
      Scenario sc = Scenario::build(ConfigTree::load_file(dir + "/config.resolved.yaml", {}, a.unsafe_lua), a.unsafe_lua);
      RunOptions opt;
      opt.quiet = a.quiet;
      opt.threads = a.threads;
      opt.out_dir = dir;
      RunResult r = sc.resume(opt);
      if (!a.quiet) std::fprintf(stderr, "run folder: %s (resumed, %llu more steps)\n", r.run_dir.c_str(), (unsigned long long)r.phase_steps);
      return 0;
    }
    if (a.command == "bench") return cmd_bench(a);
    if (a.command == "compare") return cmd_compare(a);
    if (a.command == "sweep") {
      if (a.scenario.empty() || !is_sweep_file(a.scenario)) bad_usage(a.command, "sweep needs a sweep file (`sweep:` at the top)");
      SweepOptions o;
      o.out_dir = a.out;
      o.sets = a.sets;
      o.jobs = a.jobs;
      o.quiet = a.quiet;
      o.threads = a.threads;
      o.specimen_cache = a.specimen_cache;
      engine_from(a, o);
      const std::string dir = run_sweep(a.scenario, o);
      std::fprintf(stderr, "sweep folder: %s (sweep.md, sweep.csv, sweep.json%s)\n", dir.c_str(),
                   std::filesystem::is_regular_file(dir + "/sweep.svg") ? ", sweep.svg" : "");
      return 0;
    }
    if (a.command == "tradeoff") {
      if (a.scenario.empty() || !is_tradeoff_file(a.scenario)) bad_usage(a.command, "tradeoff needs a tradeoff file (`tradeoff:` at the top)");
      TradeoffOptions o;
      o.out_dir = a.out;
      o.sets = a.sets;
      o.jobs = a.jobs;
      o.quiet = a.quiet;
      o.threads = a.threads;
      o.specimen_cache = a.specimen_cache;
      const std::string dir = run_tradeoff(a.scenario, o);
      std::fprintf(stderr, "tradeoff folder: %s (tradeoff.md, tradeoff.json, tradeoff.csv, tradeoff.svg)\n", dir.c_str());
      return 0;
    }
    if (a.command == "calibrate") {
      if (a.scenario.empty() || (!is_calibrate_file(a.scenario) && !is_suite_file(a.scenario)))
        bad_usage(a.command, "calibrate needs a calibrate file (`calibrate:` at the top) or a suite with --targets and --free");
      if (!is_calibrate_file(a.scenario) && a.free.empty()) bad_usage(a.command, "calibrate SUITE needs --free key=lo:hi[,key=lo:hi]");
      const std::string dir = run_calibrate(a.scenario, calibrate_options(a));
      std::fprintf(stderr, "calibrate folder: %s (result.md, %scalibrate.csv, calibrate.log, state.json, convergence.svg)\n", dir.c_str(),
                   std::filesystem::is_regular_file(dir + "/result.yaml") ? "result.yaml, " : "no feasible point, so no result.yaml; ");
      return 0;
    }
    bad_usage(a.command, "unknown command '" + a.command + "'");
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "rockdem: simulation failed: %s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    // The scenario's memory estimate passed but the machine did not give the memory (others use it too).
    std::fprintf(stderr, "rockdem: simulation failed: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rockdem: simulation failed: %s\n", e.what());
    return 1;
  }
}
