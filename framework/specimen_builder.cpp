// The scenario builder's SpecimenBuilder: a specimen made by another scenario is built once and kept under
// the specimen cache in a folder named by the hash of the builder's resolved configuration, so a changed
// builder builds a new specimen and an unchanged one is never built twice.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/log.hpp"
#include "framework/scenario.hpp"

namespace rockdem {

namespace {

class ScenarioSpecimenBuilder final : public SpecimenBuilder {
 public:
  SpecimenPlan plan(const std::string& scenario_path, const std::vector<std::string>& sets,
                    const std::string& state) const override {
    SpecimenPlan plan;
    plan.scenario_path = scenario_path;
    plan.sets = sets;
    plan.state = state;
    Scenario builder = Scenario::build(ConfigTree::load_file(scenario_path, sets));
    plan.saved = builder.saved_files();
    plan.walls = builder.final_walls();
    plan.groups = builder.filled_groups();
    plan.name = builder.name();
    // The key covers the resolved configuration and the bytes of every file it names (a from_file packing, a
    // Lua script): an edited file builds a new specimen instead of reusing the old one.
    std::string keyed = builder.resolved_yaml();
    const std::filesystem::path here = std::filesystem::path(scenario_path).parent_path();
    std::function<void(const YAML::Node&)> add_files = [&](const YAML::Node& n) {
      if (n.IsMap())
        for (auto it = n.begin(); it != n.end(); ++it) add_files(it->second);
      else if (n.IsSequence())
        for (const auto& item : n) add_files(item);
      else if (n.IsScalar() && n.Scalar().find_first_of("/.") != std::string::npos) {
        std::error_code ec;
        const std::filesystem::path named(n.Scalar()), f = named.is_absolute() ? named : here / named;
        if (std::filesystem::is_regular_file(f, ec)) {
          std::ifstream in(f, std::ios::binary);
          keyed += "\n# " + n.Scalar() + "\n" + std::string(std::istreambuf_iterator<char>(in), {});
        }
      }
    };
    add_files(YAML::Load(keyed));
    plan.config_hash = hex64(fnv1a(keyed.data(), keyed.size()));
    return plan;
  }

  // Runs the builder into a private folder and renames it into place: a cache entry is whole or absent.
  std::string build(const SpecimenPlan& plan, const std::string& cache, int threads, bool show_progress,
                    Logger& log) const override {
    const std::filesystem::path dir = std::filesystem::path(cache) / (plan.name + "-" + plan.config_hash);
    const std::string file = (dir / plan.state).string();
    if (std::filesystem::is_regular_file(file)) {
      log.line("load: reusing the specimen built by " + plan.scenario_path + " (" + dir.string() + ")");
      return file;
    }
    // Host and process: caches on a shared file system see builds from several nodes at once.
    char host[256] = "host";
    ::gethostname(host, sizeof host - 1);
    const std::string part = dir.string() + ".part-" + host + "-" + std::to_string(::getpid());
    std::filesystem::remove_all(part);
    log.line("load: building the specimen with " + plan.scenario_path + " in " + dir.string());
    Scenario builder = Scenario::build(ConfigTree::load_file(plan.scenario_path, plan.sets));
    RunOptions opt;
    opt.out_dir = part;
    opt.quiet = !show_progress;
    opt.threads = threads;
    try {
      builder.run(opt);
    } catch (const SimulationError& e) {
      std::error_code ec;
      std::filesystem::remove_all(part, ec);  // a half-built entry is never left where it could be taken for one
      // The user ran a lab test: say that it was the specimen that failed, and what to change there.
      throw SimulationError("building the specimen with " + plan.scenario_path + " failed: " + e.what() +
                            ". Change the specimen scenario: a smaller integration.safety, a slower growth of the "
                            "radii, or a lower installation stress");
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove_all(part, ec);
      throw;
    }
    std::error_code ec;
    std::filesystem::rename(part, dir, ec);
    if (ec) std::filesystem::remove_all(part);  // another run built it meanwhile: theirs is the same specimen
    if (!std::filesystem::is_regular_file(file)) throw SimulationError(plan.scenario_path + " did not save " + plan.state);
    return file;
  }
};

}  // namespace

const SpecimenBuilder& scenario_specimen_builder() {
  static const ScenarioSpecimenBuilder builder;
  return builder;
}

}  // namespace rockdem
