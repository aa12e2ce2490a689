// The analysis functions on synthetic curves whose answers are known by construction.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "components/analysis/macro_properties.hpp"

using namespace rockdem::analysis;

namespace {

// A compression curve with known marks: crack closure to σ_cc = 20 MPa (extra axial strain A·(2u − u²),
// u = σ/σ_cc, whose compliance vanishes at σ_cc), linear elastic (E = 60 GPa, ν = 0.25) to σ_ci = 90 MPa, then
// extra lateral expansion k1·(σ − σ_ci) + k2·(σ − σ_ci)², so the crack volumetric strain departs with a kink at
// σ_ci and the volumetric strain reverses at a known σ_cd; peak 200 MPa; bond breaks from 95 MPa; a softening
// tail after the peak.
Curve synthetic(double& sigma_cd) {
  const double E = 60e9, nu = 0.25, scc = 20e6, sci = 90e6, peak = 200e6, A = 1e-4;
  const double k1 = 0.5 * (1 - nu) / E, k2 = 1e-19;
  Curve c;
  for (int n = 0; n <= 2000; ++n) {
    const double s = peak * n / 2000.0, u = std::min(1.0, s / scc);
    const double ea = s / E + A * (2 * u - u * u);
    const double el = -nu * s / E - (s > sci ? k1 * (s - sci) + k2 * (s - sci) * (s - sci) : 0.0);
    c.axial_strain.push_back(ea);
    c.lateral_strain.push_back(el);
    c.axial_stress.push_back(s);
    c.cracks.push_back(s > 95e6 ? std::floor((s - 95e6) / 1e6) : 0.0);
  }
  for (int n = 1; n <= 100; ++n) {  // post-peak
    c.axial_strain.push_back(c.axial_strain.back() + 1e-5);
    c.lateral_strain.push_back(c.lateral_strain.back() - 3e-5);
    c.axial_stress.push_back(peak * (1 - 0.005 * n));
    c.cracks.push_back(c.cracks.back() + 5);
  }
  // dε_v/dσ = (1 − ν)/E − k1 − 2·k2·(σ − σ_ci) = 0
  sigma_cd = sci + ((1 - nu) / E - k1) / (2 * k2);
  return c;
}

}  // namespace

TEST_CASE("analysis: E and ν from the linear part of a synthetic curve", "[analysis]") {
  double scd = 0;
  Curve c = synthetic(scd);
  Elastic e = elastic_properties(c, 0.2, 0.4);  // 40–80 MPa: inside the linear part
  CHECK(e.young_modulus == Approx(60e9).epsilon(1e-6));
  CHECK(e.poisson_ratio == Approx(0.25).epsilon(1e-6));
  CHECK_THAT(e.rule, Catch::Contains("20 %"));
}

TEST_CASE("analysis: marked stresses and the five stages of a synthetic curve", "[analysis]") {
  double scd = 0;
  Curve c = synthetic(scd);
  Elastic e = elastic_properties(c, 0.2, 0.4);
  // The departure is found where the crack volumetric strain has left its plateau by tolerance × its drop
  // at the peak: after a kink of slope k1 that is tolerance·drop/k1 late, here 1.4 MPa at a tolerance of 0.5 %.
  Marked m = marked_stresses(c, e, 0.005);
  CHECK(m.peak == Approx(200e6));
  CHECK(m.sigma_cd == Approx(scd).epsilon(0.01));
  CHECK(m.sigma_ci_strain == Approx(90e6).margin(0.01 * 200e6));
  CHECK(m.sigma_ci_strain >= 90e6);  // the tolerance can only delay the detection
  CHECK(m.sigma_ci_cracks == Approx(98e6).margin(0.2e6));  // 3 breaks: 95 MPa + 3 MPa
  CHECK(m.sigma_cc == Approx(20e6).margin(2e6));
  CHECK(m.stages[0].name == "crack closure");
  CHECK(m.stages[1].stress_to == m.sigma_ci_strain);
  CHECK(m.stages[2].stress_to == m.sigma_cd);
  CHECK(m.stages[3].stress_to == m.peak);
  CHECK(m.stages[4].strain_from == Approx(m.peak_strain));
}

TEST_CASE("analysis: Mohr–Coulomb from biaxial peaks recovers φ and c", "[analysis]") {
  const double phi = 30 * std::numbers::pi / 180, c = 10e6;
  const double b = (1 + std::sin(phi)) / (1 - std::sin(phi)), a = 2 * c * std::cos(phi) / (1 - std::sin(phi));
  std::vector<std::pair<double, double>> pts;
  for (double s3 : {0.0, 5e6, 10e6, 20e6}) pts.push_back({s3, a + b * s3});
  MohrCoulomb mc = fit_mohr_coulomb(pts);
  CHECK(mc.friction_angle == Approx(phi).epsilon(1e-9));
  CHECK(mc.cohesion == Approx(c).epsilon(1e-9));
  CHECK(mc.r2 == Approx(1.0));
  CHECK_THROWS(fit_mohr_coulomb({{0, 1}}));
}

TEST_CASE("analysis: Brazilian strength 2P/(πDt)", "[analysis]") {
  CHECK(brazilian_strength(10e3, 0.05, 0.025) == Approx(2 * 10e3 / (std::numbers::pi * 0.05 * 0.025)));
}
