// The interior E and ν of a compression report against the closed form of the hexagonal lattice of equal discs
// with normal and shear springs (no disc rotates under a homogeneous strain of that lattice):
//   E = 2√3·kn·(kn + ks) / (t·(3·kn + ks)),   ν = (kn − ks) / (3·kn + ks)          (2D, plane)
// A 20 × 36 bonded lattice in uniaxial compression between frictionless platens; the report's interior rule
// (the interior discs' strain and Love–Weber stress) must give both within 0.5 %. The boundary stress over the
// interior strain, the rule it replaced, misses E by more than that on the same run: the interior carries a
// stress of its own, and the boundary figure includes the lattice's ragged ends.
#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support.hpp"

using namespace rockdem;

namespace {

struct Point {
  double stress, interior_axial_strain;
};

// The boundary stress against the interior axial strain over the report's window (30–50 % of the peak).
double boundary_over_interior_slope(const std::string& curve_csv) {
  std::ifstream in(curve_csv);
  std::string line;
  std::getline(in, line);  // metadata
  std::getline(in, line);  // names: stress is column 2, interior_axial_strain column 8
  std::vector<Point> pts;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    pts.push_back({v.at(2), v.at(8)});
  }
  double peak = 0;
  for (const Point& p : pts) peak = std::max(peak, p.stress);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Point& p : pts)
    if (p.stress >= 0.3 * peak && p.stress <= 0.5 * peak)
      n += 1, sx += p.interior_axial_strain, sy += p.stress, sxx += p.interior_axial_strain * p.interior_axial_strain,
          sxy += p.interior_axial_strain * p.stress;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_CASE("interior moduli: the hexagonal lattice's closed-form E and ν from the interior strain and stress", "[verification][measurements]") {
  const double kn = 1.0e8, t = 1.0;
  const double ks = GENERATE(1.0e8, 2.5e7);
  const double e_exact = 2 * std::sqrt(3.0) * kn * (kn + ks) / (t * (3 * kn + ks)), nu_exact = (kn - ks) / (3 * kn + ks);
  const std::string dir = test::temp_dir("interior_moduli_" + std::to_string(int(ks / 1e6)));
  std::filesystem::create_directories(dir);
  std::ostringstream yaml;
  yaml << "name: lattice_uniaxial\nseed: 1\nthickness: 1 m\nmaterial: {density: 2650 kg/m^3}\n"
       << "contact_law: {name: jiang_bond, kn: " << kn << ", ks: " << ks
       << ", tensile_strength: 2 GPa, compressive_strength: 40 GPa, shear_strength: 1 GPa, friction: 0}\n"
       << "specimen: {packer: hex_lattice, columns: 20, rows: 36, radius: 1 mm}\n"
       << "recorders: [{kind: report, phase: load, every: 20}]\n"
       << "phases:\n"
       << "  - {name: bond, modifiers: [{kind: bond_installer, gap: 1.0e-9 m}, {kind: remove_walls, walls: [left, right]}], stop: {steps: 10}}\n"
       << "  - {name: load, controllers: [{kind: platen, walls: [top, bottom], velocity: 1.0e-4 m/s}], stop: {axial_strain: 2.0e-4}}\n";
  test::write_text(dir + "/lattice.yaml", yaml.str());
  const auto r = test::run_cli("run " + dir + "/lattice.yaml --quiet --out " + dir + "/run");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const YAML::Node rep = YAML::LoadFile(dir + "/run/report.json");
  REQUIRE(rep["bonds_broken"]["shear"].as<int>() + rep["bonds_broken"]["tension"].as<int>() + rep["bonds_broken"]["rolling"].as<int>() == 0);
  const double e = rep["young_modulus_interior"].as<double>(), nu = rep["poisson_ratio_interior"].as<double>();
  INFO("ks/kn " << ks / kn << ": E " << e << " (exact " << e_exact << "), ν " << nu << " (exact " << nu_exact << ")");
  CHECK(std::abs(e / e_exact - 1) < 0.005);
  CHECK(std::abs(nu - nu_exact) < 0.005 * std::max(nu_exact, 0.2));
  const double e_old = boundary_over_interior_slope(dir + "/run/curve.csv");
  INFO("boundary stress over interior strain: " << e_old);
  CHECK(std::abs(e_old / e_exact - 1) > 0.01);
}
