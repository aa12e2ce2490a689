// The measurements a reviewer checks beside E and ν: the interior strain (an affine fit to the discs away from
// the boundaries), the ISRM moduli, and the flags, on disc sets and curves whose answers are known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "components/analysis/moduli.hpp"
#include "framework/cli/suite_parts.hpp"
#include "framework/measure.hpp"

using namespace rockdem;
using namespace rockdem::analysis;

namespace {

// A 30 × 60 square lattice of discs of radius 0.5 mm, jittered (seeded) so that no two rows are alike.
Scene disc_set() {
  Scene s;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  for (int j = 0; j < 60; ++j)
    for (int i = 0; i < 30; ++i) s.particles.add(Vec2(1e-3 * i + jitter(rng), 1e-3 * j + jitter(rng)), 0.5e-3);
  return s;
}

// u = G·X + c for every disc.
void deform(Scene& s, double gxx, double gxy, double gyx, double gyy, const Vec2& c) {
  for (Vec2& x : s.particles.pos) x = Vec2(x.x() + gxx * x.x() + gxy * x.y(), x.y() + gyx * x.x() + gyy * x.y()) + c;
}

// Stress 0 → 200 MPa in 1 MPa steps: 80 GPa up to 60 MPa, then 50 GPa to the peak; ν 0.25; breaks from 50 MPa,
// one per MPa; a softening tail.
Curve bilinear() {
  Curve c;
  for (int n = 0; n <= 200; ++n) {
    const double s = 1e6 * n, ea = s <= 60e6 ? s / 80e9 : 60e6 / 80e9 + (s - 60e6) / 50e9;
    c.axial_stress.push_back(s), c.axial_strain.push_back(ea), c.lateral_strain.push_back(-0.25 * ea);
    c.cracks.push_back(std::max(0.0, double(n - 50)));
  }
  for (int n = 1; n <= 50; ++n) {
    c.axial_stress.push_back(200e6 * (1 - 0.01 * n));
    c.axial_strain.push_back(c.axial_strain.back() + 1e-5), c.lateral_strain.push_back(c.lateral_strain.back() - 3e-5);
    c.cracks.push_back(c.cracks.back() + 3);
  }
  return c;
}

// Strain in steps of 1e-6 through the stress σ(ε); then a softening tail.
template <class F>
Curve sampled(F sigma, double peak_strain) {
  Curve c;
  for (double e = 0; e <= peak_strain + 1e-12; e += 1e-6)
    c.axial_strain.push_back(e), c.axial_stress.push_back(sigma(e)), c.lateral_strain.push_back(-0.2 * e);
  const double top = c.axial_stress.back();
  for (int n = 1; n <= 200; ++n)
    c.axial_strain.push_back(peak_strain + 1e-6 * n), c.axial_stress.push_back(top * (1 - 0.002 * n)), c.lateral_strain.push_back(-0.2 * (peak_strain + 1e-6 * n));
  return c;
}

Marked stages_of(const Curve& c) { return marked_stresses(c, elastic_properties(c, 0.3, 0.5)); }

}  // namespace

TEST_CASE("interior strain: an imposed affine field is recovered exactly", "[measurements]") {
  Scene s = disc_set();
  const StrainReference ref = StrainReference::of(s);
  // The margin: 15 % of 29.5 mm across (4.43 mm) is above 3 diameters (3 mm); 15 % of 59.5 mm along.
  REQUIRE(ref.interior.size() > 200);
  REQUIRE(ref.interior.size() < 30 * 60 * 6 / 10);  // about half of them
  for (uint32_t i : ref.interior) {
    CHECK(s.particles.pos[i].x() > -0.6e-3 + 0.15 * 30e-3 - 1e-9);
    CHECK(s.particles.pos[i].y() < 59.6e-3 - 0.15 * 60e-3 + 1e-9);
  }
  deform(s, 0.001, 0.0004, -0.0002, -0.003, Vec2(2e-5, -1e-5));
  Measures m;
  measure_interior(s, ref, m);
  CHECK(m.interior_count == ref.interior.size());
  CHECK(m.interior_axial_strain == Approx(0.003).epsilon(1e-9));
  CHECK(m.interior_lateral_strain == Approx(-0.001).epsilon(1e-9));
  CHECK(m.interior_shear_strain == Approx(-0.0001).epsilon(1e-6));
}

TEST_CASE("interior strain: discs near the boundary, however they move, do not change it", "[measurements]") {
  Scene s = disc_set();
  const StrainReference ref = StrainReference::of(s);
  deform(s, 0.0015, 0, 0, -0.004, Vec2::Zero());
  // A split, bulging, crumbling boundary: every disc outside the interior moves at random by up to a radius.
  std::vector<bool> inside(s.particles.size(), false);
  for (uint32_t i : ref.interior) inside[i] = true;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> kick(-0.5e-3, 0.5e-3);
  for (size_t i = 0; i < s.particles.size(); ++i)
    if (!inside[i]) s.particles.pos[i] += Vec2(kick(rng), kick(rng));
  Measures m;
  measure_interior(s, ref, m);
  CHECK(m.interior_axial_strain == Approx(0.004).epsilon(1e-9));
  CHECK(m.interior_lateral_strain == Approx(-0.0015).epsilon(1e-9));
  // The fit itself, direct: three points in a line cannot give a gradient.
  CHECK_FALSE(fit_affine({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}, {Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}).valid);
}

TEST_CASE("interior strain: too few interior discs leave it unmeasured", "[measurements]") {
  Scene s;
  for (int i = 0; i < 4; ++i) s.particles.add(Vec2(1e-3 * i, 0), 0.5e-3);
  const StrainReference ref = StrainReference::of(s);
  Measures m;
  measure_interior(s, ref, m);
  CHECK(std::isnan(m.interior_axial_strain));
  CHECK(m.interior_count == 0);
}

TEST_CASE("ISRM moduli: tangent, secant and initial tangent of a bilinear curve", "[measurements]") {
  const Curve c = bilinear();
  const Moduli m = isrm_moduli(c);
  CHECK(m.peak == Approx(200e6));
  CHECK(m.half_index == 100);
  CHECK(m.initial_tangent == Approx(80e9).epsilon(1e-9));                   // 10–40 MPa: the first segment
  CHECK(m.tangent_half == Approx(50e9).epsilon(1e-9));                      // 80–120 MPa: the second
  CHECK(m.secant_half == Approx(100e6 / (60e6 / 80e9 + 40e6 / 50e9)).epsilon(1e-9));  // 64.5 GPa
  CHECK(m.poisson_tangent_half == Approx(0.25).epsilon(1e-9));
  CHECK(m.axial_strain_at_peak == Approx(60e6 / 80e9 + 140e6 / 50e9));
  CHECK(m.lateral_strain_at_peak == Approx(-0.25 * m.axial_strain_at_peak));
  CHECK(m.breaks_at_half == 50);
  // Stiffer at first, softer after: no dip of the tangent below 30 % of the initial one.
  const std::vector<std::string> f = curve_flags(c, stages_of(c), m);
  CHECK(std::find(f.begin(), f.end(), "second_peak") == f.end());
}

TEST_CASE("ISRM moduli: the 50 % point is interpolated between recorded points", "[measurements]") {
  Curve c;
  for (double s : {0.0, 30e6, 70e6, 110e6, 150e6, 140e6})
    c.axial_stress.push_back(s), c.axial_strain.push_back(s / 60e9), c.lateral_strain.push_back(0);
  const Moduli m = isrm_moduli(c);
  CHECK(m.half_strain == Approx(75e6 / 60e9));
  CHECK(m.secant_half == Approx(60e9));
  CHECK(m.tangent_half == Approx(60e9));
}

TEST_CASE("flags: a reloading second peak is flagged, a smooth hardening curve is not", "[measurements]") {
  // Linear (60 GPa) to 120 MPa, a split that drops the stress to 80 MPa over 0.05 % strain, reloading at
  // 50 GPa to the peak of 200 MPa.
  const double e1 = 120e6 / 60e9, e2 = e1 + 5e-4, ep = e2 + 120e6 / 50e9;
  const Curve split = sampled([&](double e) { return e <= e1 ? 60e9 * e : e <= e2 ? 120e6 - 40e6 * (e - e1) / 5e-4 : 80e6 + 50e9 * (e - e2); }, ep);
  const Moduli ms = isrm_moduli(split);
  CHECK(ms.initial_tangent == Approx(60e9).epsilon(1e-6));
  const std::vector<std::string> fs = curve_flags(split, stages_of(split), ms);
  CHECK(std::find(fs.begin(), fs.end(), "second_peak") != fs.end());
  // The dip is found at the split: within a smoothing window (2.5 % of the peak strain) of its top.
  const long dip = second_peak_dip(split, ms);
  REQUIRE(dip >= 0);
  CHECK(std::abs(split.axial_strain[size_t(dip)] - e1) <= 0.025 * ep);
  // σ = σ_p(1 − (1 − ε/ε_p)²): the tangent falls to zero at the peak and never recovers.
  const double peak_strain = 4e-3;
  const Curve smooth = sampled([&](double e) { return 200e6 * (1 - (1 - e / peak_strain) * (1 - e / peak_strain)); }, peak_strain);
  const Moduli mh = isrm_moduli(smooth);
  const std::vector<std::string> fh = curve_flags(smooth, stages_of(smooth), mh);
  CHECK(std::find(fh.begin(), fh.end(), "second_peak") == fh.end());
  CHECK(second_peak_dip(smooth, mh) == -1);
  // Its tangent at 50 %: σ = σ_p/2 at ε = ε_p(1 − 1/√2), where dσ/dε = 2σ_p/ε_p · (1/√2).
  CHECK(mh.tangent_half == Approx(2 * 200e6 / peak_strain / std::sqrt(2.0)).epsilon(0.01));
}

TEST_CASE("flags: a stage of zero width is flagged", "[measurements]") {
  const Curve c = bilinear();
  Marked mk = stages_of(c);
  const Moduli m = isrm_moduli(c);
  for (auto& st : mk.stages) st.strain_to = st.strain_from + 1e-4;
  CHECK(curve_flags(c, mk, m).empty());
  mk.stages[1].strain_to = mk.stages[1].strain_from;  // σ_ci at σ_cc's point
  CHECK(curve_flags(c, mk, m) == std::vector<std::string>{"zero_width_stage"});
}

TEST_CASE("suite table: the interior and ISRM figures have rows, each test's flags are listed", "[measurements]") {
  const suite::Properties p{{"young_modulus", 66e9}, {"young_modulus_interior", 51e9}, {"secant_modulus_at_half_peak", 84e9}};
  const std::string md = suite::table({"jiang_bond"}, {p}, YAML::Node());
  CHECK_THAT(md, Catch::Contains("| E, interior [GPa] | 51 |") && Catch::Contains("| secant modulus at 50 % of UCS [GPa] | 84 |"));
  Json report = Json::object();
  CHECK(suite::flags_text(report) == "–");
  report["flags"] = Json::array({"second_peak", "zero_width_stage"});
  CHECK(suite::flags_text(report) == "second_peak, zero_width_stage");
}

TEST_CASE("interior stress: the area of a disc inside a rectangle, against the closed forms", "[measurements]") {
  const double r = 2e-3, full = M_PI * r * r;
  const Vec2 lo(0, 0), hi(0.1, 0.1);
  CHECK(disc_area_in_rectangle(Vec2(0.05, 0.05), r, lo, hi) == full);
  CHECK(disc_area_in_rectangle(Vec2(-0.05, 0.05), r, lo, hi) == 0);
  CHECK(disc_area_in_rectangle(Vec2(0, 0.05), r, lo, hi) == Approx(full / 2).epsilon(1e-6));   // centre on an edge
  CHECK(disc_area_in_rectangle(Vec2(0, 0), r, lo, hi) == Approx(full / 4).epsilon(1e-6));      // on a corner
  // A segment: the centre h inside the edge, the part beyond it r²·acos(h/r) − h·√(r² − h²) is outside.
  const double h = 0.7 * r, segment = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
  CHECK(disc_area_in_rectangle(Vec2(0.05, 0.1 - h), r, lo, hi) == Approx(full - segment).epsilon(1e-6));
  CHECK(disc_area_in_rectangle(Vec2(h, 0.05), r, lo, hi) == Approx(full - segment).epsilon(1e-6));
}
