// Flawed specimens end to end, on the small Lac du Bonnet specimen (r_min 0.8 mm, about 470 discs): the flaw
// modifier (open and closed), the crack analysis in the report, and bad flaw input.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support.hpp"

using namespace rockdem;
namespace fs = std::filesystem;

namespace {

const std::string flaws = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/flaws/";
const std::string small = " --set vars.r_min=0.8mm --set vars.r_max=1.328mm --quiet";

std::string run_dir(const std::string& name) {
  static const std::string root = test::temp_dir("flaws");
  return root + "/" + name;
}

// cracks.csv as rows of named fields.
std::vector<std::map<std::string, std::string>> read_cracks(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < names.size(); ++k) {
      std::string f;
      std::getline(ls, f, ',');
      row[names[k]] = f;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("flaws: a single open flaw's first cracks start at its tips and grow toward σ1", "[e2e][flaws]") {
  // The 827-disc specimen (a flaw of 12 mm is 7.5 disc diameters; on the small specimen, 5.7, too few breaks
  // gather into a crack), seeds 1–5, the flaw at 45°. Measured: the first macro-crack starts at a tip in 4 of
  // the 5 seeds (the fifth starts 5 d̄ away); every crack that starts at a tip lies 2–39° from σ1.
  int first_at_tip = 0, tip_cracks = 0;
  for (const char* seed : {"1", "2", "3", "4", "5"}) {
    const std::string out = run_dir(std::string("single_45_seed") + seed);
    auto r = test::run_cli("run " + flaws + "single_flaw.yaml --quiet --set seed=" + seed + " --out " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const YAML::Node rep = YAML::LoadFile(out + "/report.json");
    REQUIRE(rep["flaws"].size() == 1);
    CHECK(rep["flaws"][0]["angle_deg"].as<double>() == Approx(45));
    const auto cracks = read_cracks(out + "/cracks.csv");
    REQUIRE(!cracks.empty());
    first_at_tip += cracks.front().at("origin") == "tip";
    for (const auto& c : cracks) {
      if (c.at("origin") != "tip") continue;
      INFO("seed " << seed << ", crack " << c.at("id") << ": " << c.at("type") << ", " << c.at("angle_to_loading[deg]") << "° to σ1");
      CHECK(std::stod(c.at("angle_to_loading[deg]")) < 40);
      CHECK(std::stod(c.at("start_stress[Pa]")) < rep["peak_stress"].as<double>());
      ++tip_cracks;
    }
    for (const char* f : {"cracks.svg", "cracks_at_peak.svg", "fragments.csv"}) CHECK(fs::is_regular_file(out + "/" + f));
  }
  CHECK(first_at_tip >= 4);
  CHECK(tip_cracks >= 5);
}

TEST_CASE("flaws: an open flaw lowers the strength; two flaws report their geometry and coalescence", "[e2e][flaws]") {
  const std::string intact = run_dir("intact");
  auto a = test::run_cli("run " + std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/ldb/uniaxial.yaml" + small + " --out " + intact);
  REQUIRE(a.status == 0);
  const std::string two = run_dir("double_0");
  auto b = test::run_cli("run " + flaws + "double_flaw.yaml" + small + " --set vars.angle=0deg --out " + two);
  INFO(b.output);
  REQUIRE(b.status == 0);
  const YAML::Node ri = YAML::LoadFile(intact + "/report.json"), rd = YAML::LoadFile(two + "/report.json");
  CHECK(rd["peak_stress"].as<double>() < 0.9 * ri["peak_stress"].as<double>());
  REQUIRE(rd["flaw_pairs"].size() == 1);
  // Both 10 mm, the upper centred 3 mm left and the lower 3 mm right: a horizontal overlap of 4 mm, inner tips
  // (2, 6) and (-2, -6) mm from the centre: a ligament of √(4² + 12²) mm at atan2(12, 4) from the horizontal.
  const YAML::Node g = rd["flaw_pairs"][0];
  CHECK(g["overlap"].as<double>() == Approx(0.004).margin(1e-9));
  CHECK(g["spacing"].as<double>() == Approx(0.012).margin(1e-9));
  CHECK(g["ligament"].as<double>() == Approx(std::sqrt(0.004 * 0.004 + 0.012 * 0.012)).epsilon(1e-9));
  CHECK(g["bridging_angle_deg"].as<double>() == Approx(std::atan2(12.0, 4.0) * 180 / M_PI).epsilon(1e-9));
  // "none", or a mode and where the joining cracks meet the two flaws.
  const std::string category = rd["coalescence_category"].as<std::string>();
  INFO(category);
  CHECK(std::regex_match(category, std::regex("none|(tensile|shear|mixed), (tip-tip|tip-face|face-face)")));
}

TEST_CASE("flaws: a closed flaw keeps its discs and leaves the contacts across it unbonded", "[e2e][flaws]") {
  // Every touching pair bonded (no unbonded share), so that the only bonds missing are those across the flaw.
  const std::string stop = " --set 'phases.1.stop={steps: 600}' --set contact_law.unbonded_fraction=0";
  const std::string intact = run_dir("closed_intact"), open = run_dir("closed_open"), closed = run_dir("closed");
  auto a = test::run_cli("run " + flaws + "single_flaw.yaml" + small + stop + " --set 'phases.0.modifiers.0={kind: group, name: all}' --out " + intact);
  REQUIRE(a.status == 0);
  auto b = test::run_cli("run " + flaws + "single_flaw.yaml" + small + stop + " --out " + open);
  REQUIRE(b.status == 0);
  auto c = test::run_cli("run " + flaws + "single_flaw.yaml" + small + stop +
                         " --set 'phases.0.modifiers.0={kind: flaw, name: flaw, length: 12 mm, angle: 45 deg, closed: true}'"
                         " --set 'group_contact_law=[{flaws: [flaw], friction: 0.1}]' --out " + closed);
  INFO(c.output);
  REQUIRE(c.status == 0);
  CHECK_THAT(test::read_text(closed + "/log.txt"), Catch::Contains("flaw flaw: closed"));
  const YAML::Node ri = YAML::LoadFile(intact + "/report.json"), ro = YAML::LoadFile(open + "/report.json"),
                   rc = YAML::LoadFile(closed + "/report.json");
  CHECK(ro["particles"].as<int>() < ri["particles"].as<int>());
  CHECK(rc["particles"].as<int>() == ri["particles"].as<int>());
  // A 12 mm line across discs of about 2.1 mm crosses at least four contacts; none of them is bonded.
  auto bonds = [](const std::string& run) {
    std::smatch m;
    const std::string log = test::read_text(run + "/log.txt");
    REQUIRE(std::regex_search(log, m, std::regex("bond_installer: ([0-9]+) bonds")));
    return std::stoi(m[1]);
  };
  CHECK(bonds(closed) <= bonds(intact) - 4);
  CHECK(bonds(closed) >= bonds(intact) - 20);
  CHECK(rc["flaws"][0]["closed"].as<bool>());
}

TEST_CASE("flaws: a flaw outside the specimen and overlapping flaws are refused with exit 2, naming file, line and key", "[e2e][flaws][config]") {
  const std::string out = run_dir("outside");
  auto r = test::run_cli("run " + flaws + "single_flaw.yaml" + small + " --set vars.angle=0deg --set phases.0.modifiers.0.offset_x=12mm --out " + out);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains("offset_x"));
  CHECK_THAT(r.output, Catch::Contains("reaches outside the specimen"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(!fs::exists(out + "/report.json"));
  auto longer = test::run_cli("run " + flaws + "single_flaw.yaml" + small + " --set vars.angle=0deg --set vars.flaw_length=40mm --out " + run_dir("long"));
  CHECK(longer.status == 2);
  CHECK_THAT(longer.output, Catch::Contains("length") && Catch::Contains("reaches outside the specimen"));
  auto overlap = test::run_cli("run " + flaws + "double_flaw.yaml" + small + " --set vars.lower_y=5mm --set vars.lower_x=-3mm --out " + run_dir("overlap"));
  INFO(overlap.output);
  CHECK(overlap.status == 2);
  CHECK_THAT(overlap.output, Catch::Contains("overlaps flaw upper"));
}
