// The report's reviewer measurements end to end, on the small Lac du Bonnet specimen (r_min 0.8 mm): E and ν
// from the interior strain, the ISRM moduli, the strains at the peak, the damage at half the peak, the flags, and
// the interior strain columns of series.csv.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "support.hpp"

using namespace rockdem;

TEST_CASE("report: a uniaxial test reports the interior E and ν, the ISRM moduli and its flags", "[e2e][report][measurements]") {
  const std::string ldb = std::string(ROCKDEM_TESTS_DIR) + "/../scenarios/ldb/";
  const std::string out = test::temp_dir("measurements") + "/run";
  auto r = test::run_cli("run " + ldb + "uniaxial.yaml --set vars.r_min=0.8mm --set vars.r_max=1.328mm --quiet --out " + out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node rep = YAML::LoadFile(out + "/report.json");
  for (const char* k : {"young_modulus_interior", "poisson_ratio_interior", "tangent_modulus_at_half_peak", "secant_modulus_at_half_peak",
                        "poisson_ratio_tangent_at_half_peak", "initial_tangent_modulus", "axial_strain_at_peak", "lateral_strain_at_peak",
                        "broken_bond_fraction_at_half_peak"}) {
    INFO(k);
    REQUIRE(rep[k]);
    REQUIRE(rep[k].IsScalar());
    CHECK(std::isfinite(rep[k].as<double>()));
  }
  REQUIRE(rep["flags"].IsSequence());
  for (const auto& f : rep["flags"]) CHECK((f.as<std::string>() == "second_peak" || f.as<std::string>() == "zero_width_stage"));
  CHECK(rep["interior_discs"].as<int>() > 50);
  CHECK(rep["bonds_at_start"].as<int>() > 0);
  CHECK(rep["axial_strain_at_peak"].as<double>() == rep["peak_strain"].as<double>());
  CHECK(rep["lateral_strain_at_peak"].as<double>() < 0);  // the specimen widens
  const double f = rep["broken_bond_fraction_at_half_peak"].as<double>();
  CHECK((f >= 0 && f < 1));
  // The interior and the boundary see one elastic body in the same window: the same order of modulus.
  const double e = rep["young_modulus"].as<double>(), ei = rep["young_modulus_interior"].as<double>();
  INFO("E " << e << ", E interior " << ei);
  CHECK((ei > 0.5 * e && ei < 2 * e));
  CHECK(rep["secant_modulus_at_half_peak"].as<double>() > 0);
  CHECK(rep["initial_tangent_modulus"].as<double>() > 0);

  // series.csv: the interior strains are its last two columns, measured in the loading phase.
  const test::Series s = test::read_series(out + "/series.csv");
  REQUIRE(s.header.size() >= 2);
  CHECK(s.header[s.header.size() - 2] == "interior_axial_strain[-]");
  CHECK(s.header.back() == "interior_lateral_strain[-]");
  CHECK(s.header[3] == "axial_strain[-]");
  size_t load_rows = 0;
  for (size_t k = 0; k < s.rows.size(); ++k)
    if (s.rows[k][0] == "load") {
      ++load_rows;
      REQUIRE(s.rows[k].size() == s.header.size());
      CHECK(std::isfinite(s.num(k, "interior_axial_strain[-]")));
    }
  CHECK(load_rows > 10);
  const std::string md = test::read_text(out + "/report.md");
  CHECK_THAT(md, Catch::Contains("E, interior (strain and stress)") && Catch::Contains("secant modulus at 50 % of the peak") && Catch::Contains("| flags |"));
}
