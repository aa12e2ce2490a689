// The Brazilian disc packed against its circle (circle_expansion, scenarios/ldb/specimen_disc_circle.yaml): its
// rim discs lie on the circle, the same seed gives the same bytes, and the curved jaws load it on its axis.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

#include "components/analysis/rim.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

const std::string ldb = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/ldb/";

std::string run_dir(const std::string& name) {
  static const std::string root = test::temp_dir("circle_disc");
  return root + "/" + name;
}

}  // namespace

TEST_CASE("circle_expansion: every rim disc touches the circle, none leaves it, and the same seed gives the same bytes", "[e2e][genesis]") {
  // A small disc (D = 15 mm, 73 discs of the shipped sizes), packer and floater elimination as shipped.
  const std::string args = "run " + ldb + "specimen_disc_circle.yaml --quiet --set specimen.diameter=15mm --out ";
  for (const char* name : {"a", "b"}) {
    auto r = test::run_cli(args + run_dir(name));
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  CHECK(test::read_text(run_dir("a") + "/specimen.h5") == test::read_text(run_dir("b") + "/specimen.h5"));
  const Scene s = test::load_saved_scene(run_dir("a") + "/specimen.h5");
  REQUIRE(s.walls.size() == 2);
  const Wall& top = s.walls[s.wall_index("top")];
  const Vec2 centre = arc_circle(top).centre;
  const double radius = top.arc_radius, r_min = 0.6e-3;
  CHECK(radius == Approx(7.5e-3));
  CHECK(s.walls[s.wall_index("bottom")].arc_radius == radius);
  const Particles& p = s.particles;
  REQUIRE(p.size() > 50);
  // Inside the circle, but for the overlap of a contact at the installation stress (nanometres).
  double reach = 0;
  for (size_t i = 0; i < p.size(); ++i) reach = std::max(reach, (p.pos[i] - centre).norm() + p.radius[i]);
  CHECK(reach < radius + 1e-3 * r_min);
  // Every disc that sticks out farthest in some direction touches the circle, to a twentieth of r_min (measured:
  // 0.005 mm; a disc carved from a square has rim discs up to 1.1 mm inside it, scenarios/ldb/measured/).
  const analysis::RimProfile rim = analysis::rim_profile(p.pos, p.radius, centre, radius);
  INFO(rim.rim.size() << " rim discs, the deepest " << rim.deepest_gap << " m inside the circle");
  CHECK(rim.rim.size() > 15);
  CHECK(rim.deepest_gap < 0.05 * r_min);
}

TEST_CASE("circle_expansion: jaws on the circle-packed disc load it on its axis, on more than one disc, and it splits", "[e2e][lab]") {
  // 166 discs (r_min 0.8 mm), seed 1. On the carved disc the jaws bear on one disc about 21° off the axis and it
  // fails under them (scenarios/ldb/measured/brazilian_jaws.md); here one jaw bears on two rim discs 5° apart at
  // the pole, the other on one (1.5 contacts a jaw, measured in seeds 1–3 here and 1–5 at r_min 0.6 mm).
  const std::string out = run_dir("jaws");
  auto r = test::run_cli("run " + ldb + "brazilian_circle_jaws.yaml --quiet --set vars.r_min=0.8mm --set vars.r_max=1.328mm --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node report = YAML::LoadFile(out + "/report.json");
  const auto degrees = [&](const char* key) { return report[key].as<double>() * 180 / std::numbers::pi; };
  const double contacts = report["platen_contacts_at_peak"].as<double>();
  INFO("contacts on a jaw " << contacts << ", their arc " << degrees("platen_contact_arc_at_peak") << "°, "
                            << degrees("platen_contact_offset_at_peak") << "° off the axis; σ_t " << report["tensile_strength"].as<double>());
  CHECK(contacts > 1);
  CHECK(degrees("platen_contact_offset_at_peak") < 5);
  CHECK(report["split_through_centre"].as<bool>());
  CHECK(report["tensile_strength"].as<double>() > 0);
}
