#include "framework/cli/arguments.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sched.h>

#include "framework/lua_sandbox.hpp"

namespace rockdem {

void bad_usage(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "rockdem%s: %s (see rockdem %s--help)\n", command.empty() ? "" : (" " + command).c_str(), message.c_str(),
               command.empty() ? "" : (command + " ").c_str());
  std::exit(2);
}

Args parse_args(int argc, char** argv) {
  Args a;
  CLI::App app{"rockdem: a 2D distinct element (DEM) framework for rock mechanics. Exit status: 0 success, 1 the "
               "simulation failed, 2 bad input.",
               "rockdem"};
  app.set_version_flag("--version", std::string("rockdem ") + ROCKDEM_VERSION);
  app.require_subcommand(1, 1);
  uint64_t lua_instructions = 0;

  auto file = [&](CLI::App* c, const char* name, const char* what, bool required = true) {
    auto* o = c->add_option(name, a.scenario, what);
    if (required) o->required();
  };
  auto out = [&](CLI::App* c) { c->add_option("--out", a.out, "the run folder (default: a new folder under runs/)"); };
  auto sets = [&](CLI::App* c) {
    c->add_option("--set", a.sets, "override a key of the file, key.path=value (repeatable)")->allow_extra_args(false);
  };
  auto quiet = [&](CLI::App* c) { c->add_flag("--quiet", a.quiet, "no progress on stderr"); };
  auto threads = [&](CLI::App* c) {
    c->add_option("--threads", a.threads, "threads of the contact loop (results are bit-identical)")->check(CLI::Range(1, 1000000));
  };
  auto cache = [&](CLI::App* c) { c->add_option("--specimen-cache", a.specimen_cache, "where built specimens are kept and reused"); };
  auto jobs = [&](CLI::App* c) {
    c->add_option("--jobs", a.jobs, "runs at once, each in its own process")->check(CLI::Range(1, 1000000));
    cache(c);
  };
  auto engine = [&](CLI::App* c) {
    c->add_option("--engine", a.engine, "where the runs go: local (a process pool) or slurm (one job array)")
        ->check(CLI::IsMember({"local", "slurm"}));
    c->add_option("--partition", a.partition, "slurm: sbatch --partition");
    c->add_option("--account", a.account, "slurm: sbatch --account");
  };
  auto lua = [&](CLI::App* c) {
    c->add_flag("--unsafe-lua", a.unsafe_lua, "give Lua scenario files the io and os libraries");
    c->add_option("--lua-instructions", lua_instructions, "what a Lua scenario file may run while it is loaded (default 1e9)")
        ->check(CLI::PositiveNumber);
  };
  auto calibration = [&](CLI::App* c) {
    c->add_option("--targets", a.targets, "short form: the targets file");
    c->add_option("--free", a.free, "short form: free keys, key=lo:hi[:log],...")->delimiter(',')->allow_extra_args(false);
    c->add_option("--seeds", a.seeds, "seeds: a count N, or a,b,c")->delimiter(',')->allow_extra_args(false);
  };

  CLI::App* run = app.add_subcommand("run", "run a scenario (.yaml or .lua) into a run folder (report.md/.json/.svg, curve.csv, series.csv, run.h5, crack maps; framework/RUN_FOLDER.md), or a suite (`suite:`): every test, one table (suite.md, suite.json, suite.svg, a folder per test)");
  file(run, "SCENARIO", "the scenario or suite file");
  out(run), sets(run), threads(run), quiet(run), jobs(run), engine(run), lua(run);
  CLI::App* compare = app.add_subcommand("compare", "run a scenario or suite once per law on the identical specimen, side by side (compare.md, compare.json, compare.svg, cracks.svg, a run folder per law)");
  file(compare, "SCENARIO", "the scenario or suite file");
  compare->add_option("--laws", a.laws, "the laws, a,b[,c]")->delimiter(',')->allow_extra_args(false)->required();
  out(compare), sets(compare), threads(compare), quiet(compare), jobs(compare), engine(compare);
  CLI::App* check = app.add_subcommand("check", "validate a scenario, suite, sweep, tradeoff or calibrate file: exit 0, or 2 with the error");
  file(check, "FILE", "the file");
  sets(check), lua(check), calibration(check);
  CLI::App* sweep = app.add_subcommand("sweep", "a scenario over a table of values and seeds (a `sweep:` file) into sweep.md, sweep.csv, sweep.json, sweep.svg and a run folder per point; run again, it resumes");
  file(sweep, "FILE", "the sweep file");
  out(sweep), sets(sweep), threads(sweep), quiet(sweep), engine(sweep), cache(sweep);
  sweep->add_option("--jobs", a.jobs, "runs at once (local engine)")->check(CLI::Range(1, 1000000));
  CLI::App* tradeoff = app.add_subcommand("tradeoff", "speed against error of each setting (a `tradeoff:` file) into tradeoff.md, tradeoff.json, tradeoff.csv, tradeoff.svg");
  file(tradeoff, "FILE", "the tradeoff file");
  out(tradeoff), sets(tradeoff), threads(tradeoff), quiet(tradeoff), cache(tradeoff);
  tradeoff->add_option("--jobs", a.jobs, "runs at once")->check(CLI::Range(1, 1000000));
  CLI::App* calibrate = app.add_subcommand("calibrate", "fit a suite to lab targets (a `calibrate:` file, or SUITE --targets FILE --free ...) into result.md, result.yaml (the law file), calibrate.csv, calibrate.log, state.json, convergence.svg");
  file(calibrate, "FILE", "the calibrate file, or a suite with --targets and --free");
  out(calibrate), sets(calibrate), threads(calibrate), quiet(calibrate), engine(calibrate), cache(calibrate), calibration(calibrate);
  calibrate->add_option("--jobs", a.jobs, "suite runs at once")->check(CLI::Range(1, 1000000));
  calibrate->add_flag("--resume", a.resume, "continue the calibration in --out from its state.json");
  calibrate->add_option("--max-evals", a.max_evals, "evaluations at most (overrides the file's)")->check(CLI::Range(1, 1000000));
  CLI::App* resume = app.add_subcommand("resume", "continue a killed run from its checkpoint, in its own run folder");
  file(resume, "RUN_FOLDER", "the run folder");
  threads(resume), quiet(resume);
  CLI::App* contact = app.add_subcommand("contact", "the two-particle contact test into contact.csv, contact.svg, events.csv, summary.json; the breaks on stdout");
  file(contact, "TEST", "the contact-test file");
  out(contact), sets(contact), quiet(contact);
  CLI::App* list = app.add_subcommand("list", "every component with its parameter table, on stdout");
  list->add_option("KIND", a.scenario,
                   "scenario, packer, contact_law, controller, recorder, modifier, suite, sweep, tradeoff, calibrate or contact_test");
  CLI::App* bench = app.add_subcommand("bench", "run a benchmark and print particles, contacts, steps and time per particle-step on stdout (no files)");
  file(bench, "SCENARIO", "the benchmark scenario (default: scenarios/bench/granular_10k.yaml)", false);
  sets(bench), threads(bench), quiet(bench);
  bench->add_flag("--json", a.json, "the figures as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    std::exit(app.exit(e));  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::string where;
    for (const CLI::App* sub : app.get_subcommands()) where = sub->get_name();
    bad_usage(where, e.what());
  }
  a.command = app.get_subcommands().front()->get_name();
  // A thread beyond the cores waits at every step's barrier for one that is not running: on the project's
  // 2-core machine two runs of two threads at once took 5-9 times one run's time alone (framework/cli/README.md).
  // One-thread runs beyond the cores only share them, and have no barrier. The results do not change, so this
  // warns and goes on; a cluster engine's runs go to other machines' cores.
  if (cpu_set_t allowed; a.threads > 1 && a.engine == "local" && sched_getaffinity(0, sizeof allowed, &allowed) == 0) {
    const long cores = CPU_COUNT(&allowed), asked = long(a.threads) * long(a.jobs);
    if (asked > cores)
      std::fprintf(stderr, "rockdem: warning: %s%d threads on %ld core%s; threads beyond the cores wait on each other at every step (slower, the same results)\n",
                   a.jobs > 1 ? (std::to_string(a.jobs) + " runs at once × ").c_str() : "", a.threads, cores, cores == 1 ? "" : "s");
  }
  if (lua_instructions > 0) lua::set_scenario_instructions(lua_instructions);
  return a;
}

}  // namespace rockdem
