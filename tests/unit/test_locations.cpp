// Where rockdem finds its files: law and target files beside the scenario, in the shipped folders, in
// ROCKDEM_PATH; the data folder beside the program or named by ROCKDEM_DATA; the specimen cache's one default
// place and `--specimen-cache DIR` meaning DIR itself.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>

#include "framework/errors.hpp"
#include "framework/locations.hpp"
#include "support.hpp"

using namespace rockdem;
namespace fs = std::filesystem;

namespace {

// Sets (or, with nullopt, unsets) an environment variable for the scope of the test, then puts it back.
class EnvSet {
 public:
  EnvSet(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) setenv(name, value->c_str(), 1);
    else unsetenv(name);
  }
  ~EnvSet() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

const std::string source_root = fs::path(ROCKDEM_TESTS_DIR).parent_path().string();
const std::string lattice_run = "seed: 1\nspecimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}\n"
                                "phases:\n  - {name: settle, stop: {steps: 10}}\n";

std::string law_file_of(const std::string& scenario, const std::string& law) {
  return ConfigTree::load_file(scenario, {"law=" + law}).source().included.at("contact_law");
}

std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

void write_law(const std::string& file, const std::string& modulus) {
  fs::create_directories(fs::path(file).parent_path());
  test::write_text(file, "contact_law: {name: linear, modulus: " + modulus + ", friction: 0.3}\n");
}

}  // namespace

TEST_CASE("locations: a law is found beside the scenario, then in the shipped folders, then in ROCKDEM_PATH", "[config][locations]") {
  const std::string dir = test::temp_dir("law_places"), mine = dir + "/mine", scenario = dir + "/scenario/s.yaml";
  fs::create_directories(dir + "/scenario");
  test::write_text(scenario, "law: nowhere\n" + lattice_run);
  write_law(dir + "/scenario/laws/beside.yaml", "1 GPa");
  write_law(dir + "/scenario/laws/parallel_bond.yaml", "2 GPa");  // beside wins over the shipped one
  write_law(mine + "/laws/from_path.yaml", "3 GPa");
  write_law(mine + "/laws/jiang_bond.yaml", "4 GPa");  // the shipped one wins over ROCKDEM_PATH
  EnvSet path("ROCKDEM_PATH", "/nonexistent_rockdem_folder:" + mine);
  const std::string shipped = (data_dir() / "scenarios").string();

  CHECK(law_file_of(scenario, "beside") == dir + "/scenario/laws/beside.yaml");
  CHECK(law_file_of(scenario, "parallel_bond") == dir + "/scenario/laws/parallel_bond.yaml");
  const std::string jiang = law_file_of(scenario, "jiang_bond");
  CHECK_THAT(jiang, Catch::StartsWith(shipped) && Catch::EndsWith("/laws/jiang_bond.yaml"));
  CHECK(test::read_text(jiang) == test::read_text(source_root + "/scenarios/ldb/laws/jiang_bond.yaml"));
  CHECK(law_file_of(scenario, "from_path") == mine + "/laws/from_path.yaml");

  // A miss names the file, line and key, and every place looked, in order.
  const std::string miss = config_error([&] { ConfigTree::load_file(scenario); });
  CHECK_THAT(miss, Catch::StartsWith(scenario + ":1:6: law: no law file laws/nowhere.yaml; looked in " + dir +
                                     "/scenario/laws/nowhere.yaml, " + shipped + "/"));
  CHECK_THAT(miss, Catch::Contains(shipped + "/ldb/laws/nowhere.yaml") &&
                       Catch::Contains("/nonexistent_rockdem_folder/laws/nowhere.yaml, " + mine + "/laws/nowhere.yaml;"));
  CHECK_THAT(miss, Catch::Contains("expected one of: beside, from_path, jiang_bond,"));
  CHECK(miss.find('\n') == std::string::npos);
  // The command line says the same with exit status 2.
  auto r = test::run_cli("check " + scenario, "ROCKDEM_PATH=" + mine);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(mine + "/laws/nowhere.yaml"));
}

TEST_CASE("locations: a scenario's, a suite's and a calibration's targets file is looked up the same way", "[config][locations]") {
  const std::string dir = test::temp_dir("target_places");
  fs::create_directories(dir);
  test::write_text(dir + "/shipped.yaml", "targets: lac_du_bonnet.yaml\ncontact_law: {name: linear, modulus: 1 GPa, friction: 0.3}\n" + lattice_run);
  test::write_text(dir + "/missing.yaml", "contact_law: {name: linear, modulus: 1 GPa, friction: 0.3}\ntargets: granite.yaml\n" + lattice_run);
  const Scenario sc = Scenario::build(ConfigTree::load_file(dir + "/shipped.yaml"));
  CHECK(sc.targets_file() == (data_dir() / "scenarios/ldb/lac_du_bonnet.yaml").string());
  auto r = test::run_cli("check " + dir + "/missing.yaml");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::StartsWith(dir + "/missing.yaml:2:10: targets: no targets file granite.yaml; looked in " + dir +
                                         "/granite.yaml, "));
  // A suite elsewhere that names the shipped tests and targets by their relative names.
  test::write_text(dir + "/suite.yaml", "suite: mine\nlaw: jiang_bond\ntargets: lac_du_bonnet.yaml\n"
                                        "tests:\n  - {name: uniaxial, scenario: " + source_root + "/scenarios/ldb/uniaxial.yaml}\n");
  auto suite = test::run_cli("check " + dir + "/suite.yaml");
  INFO(suite.output);
  CHECK(suite.status == 0);
}

TEST_CASE("locations: the data folder is found beside the program, or named by ROCKDEM_DATA", "[config][locations]") {
  const std::string dir = test::temp_dir("data_dir");
  fs::create_directories(dir + "/bin");
  fs::copy_file(ROCKDEM_BINARY, dir + "/bin/rockdem");  // no share folder beside it, no build tree's file
  test::write_text(dir + "/s.yaml", "law: jiang_bond\n" + lattice_run);
  const std::string bin = dir + "/bin/rockdem ";
  auto alone = test::run_cli(bin + "check " + dir + "/s.yaml", "ROCKDEM_DATA= ROCKDEM_PATH=", false);
  CHECK(alone.status == 2);
  CHECK_THAT(alone.output, Catch::EndsWith("looked in " + dir + "/laws/jiang_bond.yaml\n"));
  auto bench = test::run_cli(bin + "bench", "ROCKDEM_DATA=", false);
  CHECK(bench.status == 2);
  CHECK_THAT(bench.output, Catch::Contains("cannot find its data folder") && Catch::Contains("ROCKDEM_DATA"));
  auto lua = test::run_cli(bin + "check " + source_root + "/scenarios/lua/biaxial_granular.lua", "ROCKDEM_DATA=", false);
  CHECK(lua.status == 2);
  CHECK_THAT(lua.output, Catch::Contains("module 'rockdem' not found") && Catch::Contains("ROCKDEM_DATA"));
  // Named by the variable, the shipped law and the Lua library are there again.
  CHECK(test::run_cli(bin + "check " + dir + "/s.yaml", "ROCKDEM_DATA=" + source_root, false).status == 0);
  CHECK(test::run_cli(bin + "check " + source_root + "/scenarios/lua/biaxial_granular.lua", "ROCKDEM_DATA=" + source_root, false).status == 0);
  // Installed: the share folder at the configured path from the binary's folder.
  fs::create_directories(dir + "/share/rockdem");
  fs::create_directory_symlink(source_root + "/scenarios", dir + "/share/rockdem/scenarios");
  CHECK(test::run_cli(bin + "check " + dir + "/s.yaml", "ROCKDEM_DATA=", false).status == 0);
}

TEST_CASE("specimen cache: one default place, and --specimen-cache DIR keeps the entries in DIR itself", "[locations]") {
  {
    EnvSet cache("ROCKDEM_SPECIMEN_CACHE", "/somewhere/cache"), xdg("XDG_CACHE_HOME", "/xdg"), home("HOME", "/home/u");
    CHECK(default_specimen_cache() == "/somewhere/cache");
    EnvSet no_cache("ROCKDEM_SPECIMEN_CACHE", std::nullopt);
    CHECK(default_specimen_cache() == "/xdg/rockdem/specimens");
    EnvSet relative_xdg("XDG_CACHE_HOME", "relative");  // ignored, as the XDG rules say
    const std::string tmp = fs::temp_directory_path().string();
    EnvSet real_home("HOME", tmp);
    CHECK(default_specimen_cache() == tmp + "/.cache/rockdem/specimens");
    EnvSet no_home("HOME", std::nullopt);
    const fs::path fallback = default_specimen_cache();  // the password database's home, or the temporary folder
    CHECK(fallback.is_absolute());
    CHECK_THAT(fallback.string(), Catch::EndsWith("/specimens"));
  }
  const std::string dir = test::temp_dir("cache_places");
  fs::create_directories(dir + "/home");
  test::write_text(dir + "/builder.yaml", "name: tiny_specimen\nseed: 1\ncontact_law: {name: linear, modulus: 1 GPa, friction: 0.3}\n"
                                          "specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}\n"
                                          "phases:\n  - {name: settle, stop: {steps: 10}, save_specimen: specimen.h5}\n");
  test::write_text(dir + "/loader.yaml", "seed: 1\ncontact_law: {name: linear, modulus: 1 GPa, friction: 0.3}\n"
                                         "specimen: {packer: load, scenario: builder.yaml}\n"
                                         "phases:\n  - {name: settle, stop: {steps: 10}}\n");
  auto given = test::run_cli("run " + dir + "/loader.yaml --quiet --specimen-cache " + dir + "/given --out " + dir + "/run1");
  INFO(given.output);
  REQUIRE(given.status == 0);
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir + "/given")) entries.push_back(e.path());
  REQUIRE(entries.size() == 1);
  CHECK_THAT(entries[0].filename().string(), Catch::StartsWith("tiny_specimen-"));
  CHECK(fs::is_regular_file(entries[0] / "specimen.h5"));
  // Not told, a run uses the default place, not the folder of its --out.
  auto by_default = test::run_cli("run " + dir + "/loader.yaml --quiet --out " + dir + "/run2",
                                  "env -u ROCKDEM_SPECIMEN_CACHE -u XDG_CACHE_HOME HOME=" + dir + "/home");
  INFO(by_default.output);
  REQUIRE(by_default.status == 0);
  CHECK(fs::is_regular_file(dir + "/home/.cache/rockdem/specimens/" + entries[0].filename().string() + "/specimen.h5"));
  CHECK_FALSE(fs::exists(dir + "/specimens"));
}
