// The physical bounds of a bond (contact_laws/README.md §4) in closed form, and what the laws report against them.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "contact_laws/admissibility.hpp"
#include "contact_laws/jiang_bond.hpp"
#include "contact_laws/parallel_bond.hpp"
#include "framework/random.hpp"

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

// The law skips the logarithm of the `log` envelope when the shear force is below a cheap lower bound; the
// bound must never exceed the envelope, or a bond that should break in shear would not.
TEST_CASE("envelopes: the cheap lower bound never exceeds the shear strength, and the law decides as without it", "[laws]") {
  const double rt = 3.0, rc = 40.0, rs = 7.0;
  for (const char* kind : {"log", "thin", "teardrop", "constant"}) {
    const JiangBondLaw::Params p = jiang(1, 10, 2, 0.5, kind, true);
    INFO(kind);
    double at_peak = 0, at_tenth = 0;
    for (int k = 1; k < 200000; ++k) {
      // Dense near both ends, where ln(1/χ) and 1 − χ meet or vanish.
      const double u = double(k) / 200000, chi = u < 0.5 ? std::pow(2 * u, 6) / 2 : 1 - std::pow(2 * (1 - u), 6) / 2;
      const double fn = chi * (rc + rt) - rt;
      const double exact = p.envelope.shear(fn, rt, rc, rs), bound = p.envelope.shear_lower_bound(fn, rt, rc, rs);
      REQUIRE(bound <= exact);
      if (std::abs(chi - 1 / std::numbers::e) < 1e-3) at_peak = bound / exact;
      if (std::abs(chi - 0.1) < 1e-3) at_tenth = bound / exact;
    }
    // Close enough to spare most evaluations: 0.92 of the strength at its peak, 0.67 at χ = 0.1.
    CHECK(at_peak > 0.9);
    CHECK(at_tenth > 0.65);
  }
  // The law's decision with the shortcut equals the old decision (written out here) over random loads, for
  // both interactions and both rolling strengths.
  for (const bool elliptic : {false, true})
    for (const bool plastic : {true, false}) {
      JiangBondLaw::Params p = jiang(5e6, 100e6, 20e6, plastic ? 0.5 : 0.1, "log", plastic);
      p.elliptic = elliptic;
      p.k.kn = 1e10, p.k.ks = 5e9, p.thickness = 1e-3;
      Random rng(3);
      int modes[8] = {};
      for (int trial = 0; trial < 20000; ++trial) {
        ContactKinematics k{};
        k.ri = k.rj = 1e-3;
        k.dt = 1e-8;
        const double b = p.width_factor * k.mean_radius(), bt = b * p.thickness;
        const double rt = p.sigma_t * bt, rc = p.sigma_c * bt;
        k.overlap = ((rng.uniform() * 1.2 - 0.1) * (rc + rt) - rt) / p.k.kn;
        const double fn = p.k.kn * k.overlap;  // as the law computes it
        JiangBondLaw::State s{};
        JiangBondLaw::make_bond(s, 0, 1);
        s.fs = (rng.uniform() * 2 - 1) * 1.2 * p.tau * bt;
        s.m = (rng.uniform() * 2 - 1) * 0.6 * (fn + rt > 0 ? fn + rt : rt) * b / 2;
        const double fs = s.fs, m = s.m;
        BreakMode expected = BreakMode::none;
        if (fn <= -rt) {
          expected = BreakMode::tension;
        } else if (fn >= rc) {
          expected = BreakMode::compression;
        } else {
          const double rs = p.envelope.shear(fn, rt, rc, p.tau * bt), rr = JiangBondLaw::rolling_strength(p, fn, rt, rc, rs, b);
          if (!elliptic) {
            if (std::abs(fs) >= rs) expected = BreakMode::shear;
            else if (std::abs(m) >= rr) expected = BreakMode::rolling;
          } else {
            const double a = rs > 0 ? (fs / rs) * (fs / rs) : 1e300, c = rr > 0 ? (m / rr) * (m / rr) : 1e300;
            if (a + c >= 1) expected = a >= 1 ? BreakMode::shear : (c >= 1 ? BreakMode::rolling : BreakMode::combined);
          }
        }
        const ContactForce f = JiangBondLaw::force(k, s, p);
        INFO("elliptic " << elliptic << " plastic " << plastic << " trial " << trial << " fn " << fn << " fs " << fs << " m " << m);
        REQUIRE(f.broke == expected);
        ++modes[int(f.broke) & 7];
      }
      // Every outcome the combination allows occurs often enough to mean something.
      CHECK(modes[int(BreakMode::none)] > 1000);
      CHECK(modes[int(BreakMode::shear)] > 500);
      CHECK(modes[int(BreakMode::rolling)] + modes[int(BreakMode::combined)] > 500);
    }
}
