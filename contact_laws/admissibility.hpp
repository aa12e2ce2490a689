#pragma once
// Physical admissibility of a bond's parameters (contact_laws/README.md, section 4): a bond stands for a strip
// of material of width B and thickness t with tensile strength σ_t and compressive strength σ_c, so what it
// can carry in moment and in shear at a given normal force is bounded by that strip. A law lists every bound
// its parameter set breaks; the scenario refuses the set unless it states `admissible: false`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "framework/config.hpp"

namespace rockdem {

namespace admissible {

// Strengths per unit B·t (stress) and moments per unit B²·t: every bound below is a ratio that does not
// depend on B or t, so it is checked once for the whole set.
struct Strip {
  double sigma_t, sigma_c;  // Pa

  // Width of the band crushed at σ_c when the strip is fully plastic, as a fraction of B; 0 ≤ a ≤ 1 for
  // −σ_t ≤ σ_n ≤ σ_c.
  double crushed_fraction(double sigma_n) const { return (sigma_n + sigma_t) / (sigma_c + sigma_t); }
  // Fully plastic moment M_p / (B²·t) at mean normal stress σ_n = F_n/(B·t): (σ_n + σ_t)·(1 − a)/2.
  double plastic_moment(double sigma_n) const {
    const double a = std::clamp(crushed_fraction(sigma_n), 0.0, 1.0);
    return std::max(0.0, sigma_n + sigma_t) * (1 - a) / 2;
  }
  // The Coulomb line of a material whose uniaxial strengths are σ_c and σ_t: c = √(σ_c·σ_t)/2 and
  // sin φ = (σ_c − σ_t)/(σ_c + σ_t). Any admissible stress satisfies τ ≤ c + σ_n·tan φ on every plane, the
  // strip's own plane included, whatever the stress across it: an upper bound on the shear strength.
  double cohesion() const { return std::sqrt(sigma_c * sigma_t) / 2; }
  double tan_friction() const {
    const double s = (sigma_c - sigma_t) / (sigma_c + sigma_t);
    return s / std::sqrt(std::max(1e-300, 1 - s * s));
  }
  double shear_capacity(double sigma_n) const { return std::max(0.0, cohesion() + sigma_n * tan_friction()); }
};

// Normal stresses across (−σ_t, σ_c) where the bounds are checked: dense close to both ends, where the
// strengths vanish and an envelope with an infinite slope first leaves the bound.
inline std::vector<double> normal_stress_grid(const Strip& s) {
  std::vector<double> out;
  const double span = s.sigma_c + s.sigma_t;
  for (int k = 0; k <= 2000; ++k) {
    const double chi = double(k) / 2000;
    out.push_back(-s.sigma_t + span * chi);
  }
  for (int k = 1; k <= 120; ++k) {
    const double chi = std::pow(10.0, -9.0 + 6.0 * k / 120);  // 1e-9 … 1e-3 of the range, at both ends
    out.push_back(-s.sigma_t + span * chi);
    out.push_back(s.sigma_c - span * chi);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::remove_if(out.begin(), out.end(), [&](double x) { return x <= -s.sigma_t || x >= s.sigma_c; }), out.end());
  return out;
}

inline std::string mpa(double pa) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g MPa", pa / 1e6);
  return buf;
}

// The largest ratio strength/bound over the grid and the normal stress where it occurs.
struct Worst {
  double ratio = 0, sigma_n = 0;
};
template <class Strength, class Bound>
Worst worst_ratio(const Strip& s, Strength strength, Bound bound) {
  Worst w;
  for (double sn : normal_stress_grid(s)) {
    const double b = bound(sn), x = strength(sn);
    const double r = b > 0 ? x / b : (x > 0 ? 1e300 : 0);
    if (r > w.ratio) w = {r, sn};
  }
  return w;
}

// Residual friction of a broken bond, and of two grains in contact: rock surfaces slide at μ 0.6–0.85
// (Byerlee 1978); 1.0 leaves room for roughness. Above it the "friction" buys strength no surface has.
inline constexpr double max_friction = 1.0;

inline void check_friction(std::vector<Violation>& out, const char* key, double mu) {
  if (mu > max_friction) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s %.3g exceeds %.2g, the top of measured rock friction (Byerlee 1978: 0.6–0.85)", key, mu,
                  max_friction);
    out.push_back({key, buf});
  }
}

}  // namespace admissible
}  // namespace rockdem
