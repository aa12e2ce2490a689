// Quantities with units, parameter tables and the bad-input corpus: every file under tests/bad_input/ must be
// refused with exit status 2 and a one-line message naming file, line and key.
#include <catch2/catch.hpp>
#include <filesystem>
#include <numbers>

#include "framework/registry.hpp"
#include "framework/scenario.hpp"
#include "support.hpp"

using namespace rockdem;

TEST_CASE("units: quantities convert to SI and carry their dimension", "[units]") {
  bool has_unit = false;
  auto q = units::parse("200 MPa", has_unit);
  CHECK(has_unit);
  CHECK(q.value == Approx(200e6));
  CHECK(q.dim == units::stress);
  CHECK(units::parse("0.27 mm", has_unit).value == Approx(0.27e-3));
  CHECK(units::parse("62 GPa", has_unit).value == Approx(62e9));
  CHECK(units::parse("2630 kg/m^3", has_unit).dim == units::density);
  CHECK(units::parse("1e-3 /s", has_unit).dim == units::rate);
  CHECK(units::parse("1e-3 /s", has_unit).value == Approx(1e-3));
  CHECK(units::parse("30 deg", has_unit).value == Approx(std::numbers::pi / 6));
  CHECK(units::parse("30 deg", has_unit).dim == units::angle);
  CHECK(units::parse("5 kN/m", has_unit).dim == units::stiffness);
  CHECK(units::parse("0.05 m/s", has_unit).dim == units::velocity);
  auto plain = units::parse("1.5e5", has_unit);
  CHECK_FALSE(has_unit);
  CHECK(plain.value == 1.5e5);
  CHECK_THROWS_AS(units::parse("3 furlongs", has_unit), std::invalid_argument);
  CHECK_THROWS_AS(units::parse("MPa", has_unit), std::invalid_argument);
}

TEST_CASE("units: every SI prefix on every SI unit, the micro sign, and the field's units outside SI", "[units]") {
  bool has_unit = false;
  const std::pair<const char*, double> prefixes[] = {{"Q", 1e30}, {"R", 1e27}, {"Y", 1e24}, {"Z", 1e21}, {"E", 1e18}, {"P", 1e15},
                                                     {"T", 1e12}, {"G", 1e9},  {"M", 1e6},  {"k", 1e3},  {"h", 1e2},  {"da", 10},
                                                     {"d", 0.1},  {"c", 1e-2}, {"m", 1e-3}, {"u", 1e-6}, {"\u00b5", 1e-6}, {"\u03bc", 1e-6},
                                                     {"n", 1e-9}, {"p", 1e-12}, {"f", 1e-15}, {"a", 1e-18}, {"z", 1e-21}, {"y", 1e-24},
                                                     {"r", 1e-27}, {"q", 1e-30}};
  const std::pair<const char*, units::Dim> si[] = {{"m", units::length}, {"s", units::time}, {"Hz", units::rate}, {"N", units::force},
                                                   {"Pa", units::stress}, {"J", units::energy}, {"rad", units::angle}};
  for (const auto& [unit, dim] : si)
    for (const auto& [prefix, factor] : prefixes) {
      const std::string text = std::string("2 ") + prefix + unit;
      INFO(text);
      const auto q = units::parse(text, has_unit);
      CHECK(q.value == Approx(2 * factor));
      CHECK(q.dim == dim);
    }
  // The gram takes the prefixes and the kilogram is the SI unit.
  CHECK(units::parse("3 kg", has_unit).value == 3);
  CHECK(units::parse("3 mg", has_unit).value == Approx(3e-6));
  CHECK(units::parse("3 Mg", has_unit).value == Approx(3e3));
  CHECK(units::parse("1 TPa", has_unit).value == Approx(1e12));
  CHECK(units::parse("5 kN*mm", has_unit).value == Approx(5));
  CHECK(units::parse("2 bar", has_unit).value == Approx(2e5));
  CHECK(units::parse("1.5 h", has_unit).value == Approx(5400));
  CHECK(units::parse("1 t/m^3", has_unit).dim == units::density);
  CHECK(units::parse("2 rad/s", has_unit).dim == units::angular_velocity);
  CHECK_THROWS_AS(units::parse("1 kdeg", has_unit), std::invalid_argument);  // no prefixes outside SI
  CHECK_THROWS_AS(units::parse("1 XPa", has_unit), std::invalid_argument);
}

TEST_CASE("vars: $name inside a string takes the var's text; a whole $name its value; $$ is a dollar", "[config]") {
  const std::string dir = test::temp_dir("vars_in_strings");
  std::filesystem::create_directories(dir);
  test::write_text(dir + "/s.yaml", R"(vars: {n: 12, chain: beam, size: 2 mm, alias: $size, list: [1, 2], stem: "${chain}$n", cost: "$$3"}
file: chain$n.txt
whole: $stem
inside: a_${stem}_b
money: $cost and ${cost}
name: ${chain}_${n}_of_$size
price: $$5 and $$n
radius: $alias
many: [$n, "r=${n}mm"]
)");
  const ConfigNode root = ConfigTree::load_file(dir + "/s.yaml");
  CHECK(root.child("file").as_string() == "chain12.txt");
  // A var's own references are expanded where it is used, whole or inside a string alike.
  CHECK(root.child("whole").as_string() == "beam12");
  CHECK(root.child("inside").as_string() == "a_beam12_b");
  CHECK(root.child("money").as_string() == "$3 and $3");
  CHECK(root.child("name").as_string() == "beam_12_of_2 mm");
  CHECK(root.child("price").as_string() == "$5 and $n");
  CHECK(root.child("radius").as_number(units::length) == Approx(2e-3));
  CHECK(root.child("many").at(0).as_integer() == 12);
  CHECK(root.child("many").at(1).as_string() == "r=12mm");
  const std::pair<const char*, const char*> bad[] = {
      {"file: chain$m.txt", "no variable 'm' in vars"},
      {"file: a$list", "the var 'list' is a list; only a single value can go inside a string"},
      {"file: cost 5$", "'$' must start a var"},
      {"file: ${n", "'$' must start a var"},
      {"file: $loop", "a cycle of vars through strings"}};
  for (const auto& [line, message] : bad) {
    INFO(line);
    test::write_text(dir + "/bad.yaml", std::string("vars: {n: 1, list: [1, 2], loop: \"x$loop\"}\n") + line + "\n");
    try {
      ConfigTree::load_file(dir + "/bad.yaml");
      FAIL("accepted");
    } catch (const ConfigError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith(dir + "/bad.yaml:2:") && Catch::Contains("file: ") && Catch::Contains(message));
    }
  }
}

TEST_CASE("config: a table fills defaults into the tree and rejects what it does not know", "[config]") {
  ParamTable t;
  t.number("stress", units::stress, "a stress").above(0);
  t.number("friction", units::none, "a friction").def(0.5).min(0);
  ConfigNode n = test::yaml("{stress: 2 MPa}");
  Params p = t.read(n);
  CHECK(p.num("stress") == Approx(2e6));
  CHECK(p.num("friction") == 0.5);
  CHECK(n.yaml()["friction"].as<double>() == 0.5);  // the resolved tree shows the default
  CHECK_THROWS_AS(t.read(test::yaml("{stress: 2 MPa, fricton: 0.3}")), ConfigError);
  CHECK_THROWS_WITH(t.read(test::yaml("{stress: 2 MPa, friction: 3 MPa}")), Catch::Contains("friction") && Catch::Contains("dimension Pa"));
  CHECK_THROWS_WITH(t.read(test::yaml("{stress: -1 MPa}")), Catch::Contains("out of range"));
}

TEST_CASE("config: every file of the bad-input corpus is refused with file, line and key", "[config][cli]") {
  const std::string dir = std::string(ROCKDEM_TESTS_DIR) + "/bad_input";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const std::string path = entry.path().string();
    // The first line of each file says what the message must contain: "# expect: <text>".
    std::string first = test::read_text(path).substr(0, test::read_text(path).find('\n'));
    REQUIRE(first.starts_with("# expect: "));
    std::string expect = first.substr(10);
    auto r = test::run_cli("check " + path);
    INFO(path << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Catch::Contains(expect));
    CHECK_THAT(r.output, Catch::StartsWith(path + ":"));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);  // one line
  }
  CHECK(files >= 20);
}

TEST_CASE("config: a scenario's law parameters leave the catalogue's defaults as they were", "[config]") {
  // The wall block inherits contact_law's values through a copy of the law's table; that copy once wrote
  // them into the catalogue's own defaults, so a second scenario in the same process (a test binary, a Lua
  // driver) inherited the first one's unbonded_fraction.
  auto default_of = [](const std::string& key) {
    return Catalog::get().contact_laws.find("jiang_bond")->table.find(key)->default_text();
  };
  const std::string before = default_of("unbonded_fraction"), friction_before = default_of("friction");
  Scenario::build(test::yaml(R"(seed: 1
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 40 MPa, shear_strength: 1 MPa, unbonded_fraction: 0.3, friction: 0.9}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases: [{name: rest, stop: {steps: 1}}]
)"));
  CHECK(before == "0");
  CHECK(default_of("unbonded_fraction") == before);
  CHECK(default_of("friction") == friction_before);
}

TEST_CASE("config: a missing scenario file and a bad --set are bad input", "[config][cli]") {
  auto missing = test::run_cli("check /nonexistent/scenario.yaml");
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Catch::Contains("no such file"));
  std::string good = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/biaxial_granular.yaml";
  auto bad_set = test::run_cli("check " + good + " --set contact_law.friction=3MPa");
  CHECK(bad_set.status == 2);
  CHECK_THAT(bad_set.output, Catch::Contains("--set contact_law.friction=3MPa"));
  // A key a --set made up is the --set's, even when the block it lands in is in the file.
  auto made_up = test::run_cli("check " + good + " --set specimen.bogus.x=1");
  CHECK(made_up.status == 2);
  CHECK_THAT(made_up.output, Catch::StartsWith(good + ": --set specimen.bogus.x=1: specimen.bogus: unknown key"));
  auto ok = test::run_cli("check " + good);
  CHECK(ok.status == 0);
}

TEST_CASE("list: every registered component prints its parameter table", "[cli]") {
  auto r = test::run_cli("list");
  CHECK(r.status == 0);
  for (const char* name : {"linear", "radius_expansion", "from_file", "hex_lattice", "load", "platen", "servo_wall", "series"})
    CHECK_THAT(r.output, Catch::Contains(std::string("`") + name + "`"));
  CHECK_THAT(r.output, Catch::Contains("| friction | Coulomb friction coefficient μ | - | 0.5 | >= 0 |"));
}

TEST_CASE("docs: components/README.md's table names every registered component", "[docs]") {
  const std::string readme = test::read_text(std::string(ROCKDEM_TESTS_DIR) + "/../components/README.md");
  const Catalog& c = Catalog::get();
  auto check = [&](const auto& reg) {
    for (const auto& e : reg.entries) {
      INFO(e.name);
      CHECK_THAT(readme, Catch::Contains("| `" + e.name + "` |"));
    }
  };
  check(c.packers);
  check(c.contact_laws);
  check(c.controllers);
  check(c.recorders);
}

TEST_CASE("docs: the parameter pages are what rockdem list prints (regenerate with .ci/docs)", "[docs]") {
  const std::string root = std::string(ROCKDEM_TESTS_DIR) + "/..";
  auto body = [](const std::string& text) { return text.substr(text.find("\n### ") + 1); };
  CHECK(body(test::read_text(root + "/contact_laws/PARAMETERS.md")) == test::run_cli("list contact_law").output);
  std::string all;
  for (const char* kind : {"scenario", "packer", "controller", "recorder", "modifier", "suite", "sweep", "tradeoff", "calibrate", "contact_test"})
    all += test::run_cli(std::string("list ") + kind).output;
  CHECK(body(test::read_text(root + "/components/PARAMETERS.md")) == all);
}

TEST_CASE("scenarios: every shipped scenario and suite passes rockdem check", "[config][cli]") {
  const std::string root = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios";
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string path = e.path().string();
    // Law parameter sets and lab targets are data that scenarios include; contact tests run with `contact`.
    if (e.path().extension() != ".yaml" || path.find("/laws/") != std::string::npos || e.path().filename() == "lac_du_bonnet.yaml")
      continue;
    if (test::read_text(path).find("\ncontact_test:") != std::string::npos) continue;
    auto r = test::run_cli("check " + path);
    INFO(r.output);
    CHECK(r.status == 0);
    ++checked;
  }
  CHECK(checked >= 20);
}

TEST_CASE("cli: --help lists the commands, COMMAND --help its options, --version the version; a mistake is one line, exit 2", "[cli]") {
  auto help = test::run_cli("--help");
  CHECK(help.status == 0);
  for (const char* c : {"run", "compare", "check", "sweep", "tradeoff", "calibrate", "resume", "contact", "list", "bench"})
    CHECK_THAT(help.output, Catch::Contains(std::string("  ") + c + " "));
  auto sweep = test::run_cli("sweep --help");
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Catch::Contains("--engine") && Catch::Contains("--partition") && Catch::Contains("--jobs"));
  auto version = test::run_cli("--version");
  CHECK(version.status == 0);
  CHECK_THAT(version.output, Catch::StartsWith("rockdem " ROCKDEM_VERSION));
  // One command line: an option means the same in every command that takes it, and every command that runs
  // takes --quiet; each command's help says what it writes.
  const std::vector<std::pair<std::string, std::vector<std::string>>> takes = {
      {"run", {"--out", "--set", "--threads", "--quiet", "--jobs", "--specimen-cache"}},
      {"compare", {"--out", "--set", "--threads", "--quiet", "--jobs", "--specimen-cache"}},
      {"sweep", {"--out", "--set", "--threads", "--quiet", "--jobs", "--specimen-cache"}},
      {"tradeoff", {"--out", "--set", "--threads", "--quiet", "--jobs", "--specimen-cache"}},
      {"calibrate", {"--out", "--set", "--threads", "--quiet", "--jobs", "--specimen-cache"}},
      {"resume", {"--threads", "--quiet"}},
      {"contact", {"--out", "--set", "--quiet"}},
      {"bench", {"--set", "--threads", "--quiet"}},
      {"check", {"--set"}}};
  for (const auto& [command, options] : takes) {
    auto h = test::run_cli(command + " --help");
    INFO(command << " --help: " << h.output);
    CHECK(h.status == 0);
    for (const auto& o : options) CHECK_THAT(h.output, Catch::Contains("  " + o + " "));
  }
  for (const char* writes : {"report.md", "compare.md", "sweep.md", "tradeoff.md", "result.yaml", "contact.csv", "on stdout (no files)"})
    CHECK_THAT(help.output, Catch::Contains(writes));
  for (const char* bad : {"run", "run a.yaml --jobs 0", "run a.yaml --bogus", "sweep a.yaml --engine pbs", "frobnicate"}) {
    auto r = test::run_cli(bad);
    INFO(bad << ": " << r.output);
    CHECK(r.status == 2);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_THAT(r.output, Catch::Contains("--help"));
  }
}
