// `load`: the specimen saved by another run (specimen.h5 or run.h5), restored bit for bit: positions,
// velocities, masses, walls and — when the law is the same — every contact's state. This is what makes a
// comparison of two laws start from the identical specimen.
#include <filesystem>

#include "framework/errors.hpp"
#include "framework/hdf5_io.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class LoadSpecimen final : public Packer {
 public:
  LoadSpecimen(std::string path, std::vector<std::string> walls, bool reset_clock)
      : path_(std::move(path)), walls_(std::move(walls)), reset_clock_(reset_clock) {}

  void pack(Simulation& sim, const BuildContext& ctx, Progress*) override {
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
  std::string describe() const override { return "specimen from " + path_; }
  std::vector<std::string> wall_names() const override { return walls_; }

 private:
  std::string path_;
  std::vector<std::string> walls_;
  bool reset_clock_;
};

}  // namespace

void register_load(Catalog& c) {
  ParamTable t;
  t.string("file", "state file written by a run (specimen.h5 or run.h5), relative to the scenario's folder");
  t.boolean("reset_clock", "start time and step count from zero").def(true);
  c.packers.add({"load", "a specimen saved by another run, restored bit for bit", t,
                 [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Packer> {
                   std::string name = p.str("file");
                   std::string path = (name.starts_with("/") || ctx.scenario_dir.empty()) ? name : ctx.scenario_dir + "/" + name;
                   if (!std::filesystem::is_regular_file(path)) p.node("file").fail("no such specimen file '" + path + "'");
                   // Reading the wall names now validates the file and lets controllers be checked before anything runs.
                   std::vector<std::string> walls;
                   try {
                     walls = read_wall_names(path);
                     for (const auto& g : read_group_names(path)) ctx.groups_filled->push_back(g);
                   } catch (const ConfigError& e) {
                     p.node("file").fail(e.what());
                   }
                   return std::make_unique<LoadSpecimen>(path, walls, p.flag("reset_clock"));
                 }});
}

}  // namespace rockdem
