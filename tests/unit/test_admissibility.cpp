// The physical bounds of a bond (contact_laws/README.md §4) in closed form, and what the laws report against them.
#include <catch2/catch.hpp>

#include <cmath>

#include "contact_laws/admissibility.hpp"
#include "contact_laws/jiang_bond.hpp"
#include "contact_laws/parallel_bond.hpp"

using namespace rockdem;

namespace {
JiangBondLaw::Params jiang(double st, double sc, double tau, double rho, const char* envelope, bool plastic) {
  JiangBondLaw::Params p;
  p.width_factor = 1;
  p.sigma_t = st, p.sigma_c = sc, p.tau = tau, p.rolling_factor = rho;
  p.envelope.kind = std::string(envelope) == "log"        ? EnvelopeKind::log
                    : std::string(envelope) == "teardrop" ? EnvelopeKind::teardrop
                    : std::string(envelope) == "thin"     ? EnvelopeKind::thin
                                                          : EnvelopeKind::constant;
  p.envelope.set_peak(0.3);
  p.plastic_rolling = plastic;
  p.friction = 0.5, p.rolling_residual = 1;
  return p;
}
bool names(const std::vector<Violation>& v, const std::string& key) {
  for (const auto& x : v)
    if (x.key == key) return true;
  return false;
}
}  // namespace

TEST_CASE("admissibility: the strip's fully plastic moment and Coulomb line in closed form", "[admissibility]") {
  // σ_c = σ_t = σ, F_n = 0: half the strip in compression, M_p = σ·t·B²/4.
  const admissible::Strip equal{10e6, 10e6};
  CHECK(equal.plastic_moment(0) == Approx(10e6 / 4));
  CHECK(equal.plastic_moment(-10e6) == 0);  // at the tensile limit
  CHECK(equal.plastic_moment(10e6) == 0);   // at crushing
  // The shipped Lac du Bonnet set of session 2: M_p(0) = σ_t·(1 − χ₀)/2 = 24.39 MPa (per B²·t).
  const admissible::Strip ldb{50e6, 2011e6};
  CHECK(ldb.plastic_moment(0) == Approx(24.39e6).epsilon(1e-3));
  // Coulomb through the uniaxial strengths: c = √(σ_c σ_t)/2, sin φ = (σ_c − σ_t)/(σ_c + σ_t); the line
  // meets the uniaxial compression circle (σ_c/2, σ_c/2): distance from centre to line equals the radius.
  const double c = ldb.cohesion(), t = ldb.tan_friction();
  CHECK(c == Approx(std::sqrt(50e6 * 2011e6) / 2));
  const double phi = std::atan(t);
  CHECK(std::sin(phi) == Approx(1961.0 / 2061.0));
  CHECK((c + 2011e6 / 2 * t) * std::cos(phi) == Approx(2011e6 / 2));  // tangent to the compression circle
  CHECK((c - 50e6 / 2 * t) * std::cos(phi) == Approx(50e6 / 2));      // and to the tension circle
}

TEST_CASE("admissibility: jiang_bond sets inside and outside the bounds", "[admissibility]") {
  // The earlier calibrated set: R_r = 2.443·B·R_s, 17× M_p at F_n = 0, and R_s above the Coulomb line.
  auto old = jiang(50e6, 2011e6, 700e6, 2.443, "log", false);
  old.friction = 1.2;
  const auto v = JiangBondLaw::admissibility(old);
  CHECK(names(v, "rolling_factor"));
  CHECK(names(v, "shear_strength"));
  CHECK(names(v, "friction"));
  // Plastic rolling with ρ_r ≤ 1 is inside the moment bound by construction, whatever the envelope.
  CHECK(JiangBondLaw::admissibility(jiang(10e6, 400e6, 5e6, 1.0, "teardrop", true)).empty());
  CHECK(names(JiangBondLaw::admissibility(jiang(10e6, 400e6, 5e6, 1.01, "teardrop", true)), "rolling_factor"));
  // A constant strength does not vanish at −R_t, where the Coulomb capacity is c − σ_t·tan φ (small).
  CHECK(names(JiangBondLaw::admissibility(jiang(10e6, 400e6, 5e6, 0.5, "constant", true)), "shear_strength"));
  // The thin bond (√) is admissible exactly while τ² ≤ 4·σ_t·tan φ·(c − σ_t·tan φ).
  const admissible::Strip s{10e6, 400e6};
  const double tau_max = std::sqrt(4 * 10e6 * s.tan_friction() * (s.cohesion() - 10e6 * s.tan_friction()));
  CHECK(JiangBondLaw::admissibility(jiang(10e6, 400e6, 0.98 * tau_max, 0.5, "thin", true)).empty());
  CHECK(names(JiangBondLaw::admissibility(jiang(10e6, 400e6, 1.02 * tau_max, 0.5, "thin", true)), "shear_strength"));
  // Residual rolling beyond the strip's edge, and a bond wider than the disc.
  auto wide = jiang(10e6, 400e6, 5e6, 0.5, "teardrop", true);
  wide.rolling_residual = 3.5;
  wide.width_factor = 1.2;
  CHECK(names(JiangBondLaw::admissibility(wide), "rolling_residual"));
  CHECK(names(JiangBondLaw::admissibility(wide), "width_factor"));
}

TEST_CASE("admissibility: plastic rolling strength follows M_p(F_n) in the law", "[admissibility]") {
  auto p = jiang(2e6, 20e6, 1e6, 0.5, "teardrop", true);
  p.thickness = 0.01;
  // B = 1 mm, t = 10 mm: R_t = 20 N, R_c = 200 N; at F_n = 60.9 N, M_p = 80.9·1e-3·(1 − 80.9/220)/2.
  const double rr = JiangBondLaw::rolling_strength(p, 60.9, 20, 200, 0, 1e-3);
  CHECK(rr == Approx(0.5 * 80.9e-3 * (1 - 80.9 / 220) / 2));
}

TEST_CASE("admissibility: parallel_bond within Potyondy & Cundall's definitions", "[admissibility]") {
  ParallelBondLaw::Params p;
  p.radius_multiplier = 1, p.friction = 0.5;
  CHECK(ParallelBondLaw::admissibility(p).empty());
  p.radius_multiplier = 1.5;
  CHECK(names(ParallelBondLaw::admissibility(p), "radius_multiplier"));
}
