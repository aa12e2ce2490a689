// `load`: a specimen saved by another run (specimen.h5 or run.h5), restored bit for bit: positions,
// velocities, masses, walls and — when the law is the same — every contact's state. This is what makes a
// comparison of two laws start from the identical specimen.
// With `scenario:` instead of `file:`, the specimen is built by that scenario the first time and reused after:
// it is kept under the specimen cache in a folder named by the hash of the builder's resolved configuration,
// so a changed builder builds a new specimen and an unchanged one is never built twice.
#include <unistd.h>

#include <filesystem>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/hdf5_io.hpp"
#include "framework/registry.hpp"
#include "framework/scenario.hpp"

namespace rockdem {

namespace {

struct Builder {
  std::string scenario_path, state, name, config_hash;
  std::vector<std::string> sets;  // vars handed to the builder, as --set vars.NAME=value
};

class LoadSpecimen final : public Packer {
 public:
  LoadSpecimen(std::string path, std::vector<std::string> walls, bool reset_clock, std::optional<Builder> builder)
      : path_(std::move(path)), walls_(std::move(walls)), reset_clock_(reset_clock), builder_(std::move(builder)) {}

  void pack(Simulation& sim, const BuildContext& ctx, Progress* progress) override {
    if (builder_) path_ = build(sim, *ctx.specimen_cache, progress && progress->enabled());
    std::string note;
    load_state(path_, sim, note);
    // Group bits follow this scenario's numbering: the file's groups are matched by name.
    const std::vector<std::string> saved = sim.scene.group_names;
    std::vector<uint64_t> bit_of(saved.size());
    for (size_t g = 0; g < saved.size(); ++g) bit_of[g] = ctx.group_bit(saved[g], ConfigNode());
    for (uint64_t& m : sim.scene.particles.groups) {
      uint64_t out = 0;
      for (size_t g = 0; g < saved.size(); ++g)
        if (m & (uint64_t(1) << g)) out |= bit_of[g];
      m = out;
    }
    sim.scene.group_names = *ctx.groups;
    ++sim.scene.groups_version;
    if (!note.empty()) sim.log.line("load: " + note);
    if (reset_clock_) {
      sim.scene.time = 0;
      sim.scene.step = 0;
    }
    sim.log.line("load: " + std::to_string(sim.scene.particles.size()) + " particles from " + path_);
  }
  std::string describe() const override { return "specimen from " + (builder_ ? builder_->scenario_path : path_); }
  std::vector<std::string> wall_names() const override { return walls_; }

 private:
  // Runs the builder into a private folder and renames it into place: a cache entry is whole or absent.
  std::string build(Simulation& sim, const std::string& cache, bool show_progress) const {
    const std::filesystem::path dir = std::filesystem::path(cache) / "specimens" / (builder_->name + "-" + builder_->config_hash);
    const std::string file = (dir / builder_->state).string();
    if (std::filesystem::is_regular_file(file)) {
      sim.log.line("load: reusing the specimen built by " + builder_->scenario_path + " (" + dir.string() + ")");
      return file;
    }
    const std::string part = dir.string() + ".part-" + std::to_string(::getpid());
    std::filesystem::remove_all(part);
    sim.log.line("load: building the specimen with " + builder_->scenario_path + " in " + dir.string());
    Scenario builder = Scenario::build(ConfigTree::load_file(builder_->scenario_path, builder_->sets));
    RunOptions opt;
    opt.out_dir = part;
    opt.quiet = !show_progress;
    opt.threads = sim.threads;
    builder.run(opt);
    std::error_code ec;
    std::filesystem::rename(part, dir, ec);
    if (ec) std::filesystem::remove_all(part);  // another run built it meanwhile: theirs is the same specimen
    if (!std::filesystem::is_regular_file(file)) throw SimulationError(builder_->scenario_path + " did not save " + builder_->state);
    return file;
  }

  std::string path_;
  std::vector<std::string> walls_;
  bool reset_clock_;
  std::optional<Builder> builder_;
};

std::string relative_to(const BuildContext& ctx, const std::string& name) {
  return (name.starts_with("/") || ctx.scenario_dir.empty()) ? name : ctx.scenario_dir + "/" + name;
}

}  // namespace

void register_load(Catalog& c) {
  ParamTable t;
  t.string("file", "state file written by a run (specimen.h5 or run.h5), relative to the scenario's folder").optional();
  t.string("scenario", "or: the scenario that builds the specimen (run once, then reused from the specimen cache)").optional();
  t.string("state", "with scenario: the file its phase saves (save_specimen)").def("specimen.h5");
  t.block("vars", "with scenario: values for the builder's vars (specimen size, particle size)").optional();
  t.boolean("reset_clock", "start time and step count from zero").def(true);
  c.packers.add({"load", "a specimen saved by another run, or built once by a specimen scenario and reused; restored bit for bit", t,
                 [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Packer> {
                   if (p.has("file") == p.has("scenario")) p.block().fail("give exactly one of file (a state file) or scenario (a specimen builder)");
                   std::vector<std::string> walls;
                   if (p.has("scenario")) {
                     Builder b;
                     b.scenario_path = relative_to(ctx, p.str("scenario"));
                     b.state = p.str("state");
                     b.sets = vars_overrides(p.block().child("vars"));
                     if (!std::filesystem::is_regular_file(b.scenario_path))
                       p.node("scenario").fail("no such scenario '" + b.scenario_path + "'");
                     // Built (not run) now, so that its errors and the walls and groups it leaves are known before anything runs.
                     Scenario builder = [&] {
                       try {
                         return Scenario::build(ConfigTree::load_file(b.scenario_path, b.sets));
                       } catch (const ConfigError& e) {
                         p.node("scenario").fail(std::string("the specimen scenario is invalid: ") + e.what());
                       }
                     }();
                     const auto saved = builder.saved_files();
                     if (std::find(saved.begin(), saved.end(), b.state) == saved.end())
                       p.node("state").fail("the specimen scenario saves no '" + b.state + "' (add save_specimen: " + b.state + " to a phase)");
                     walls = builder.final_walls();
                     for (const auto& g : builder.filled_groups()) ctx.groups_filled->push_back(g);
                     b.name = builder.name();
                     const std::string resolved = builder.resolved_yaml();
                     b.config_hash = hex64(fnv1a(resolved.data(), resolved.size()));
                     return std::make_unique<LoadSpecimen>(std::string(), walls, p.flag("reset_clock"), b);
                   }
                   const std::string path = relative_to(ctx, p.str("file"));
                   if (!std::filesystem::is_regular_file(path)) p.node("file").fail("no such specimen file '" + path + "'");
                   // Reading the wall names now validates the file and lets controllers be checked before anything runs.
                   try {
                     walls = read_wall_names(path);
                     for (const auto& g : read_group_names(path)) ctx.groups_filled->push_back(g);
                   } catch (const ConfigError& e) {
                     p.node("file").fail(e.what());
                   }
                   return std::make_unique<LoadSpecimen>(path, walls, p.flag("reset_clock"), std::nullopt);
                 }});
}

}  // namespace rockdem
