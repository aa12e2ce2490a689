#include "components/analysis/macro_properties.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rockdem::analysis {

namespace {

size_t peak_index(const Curve& c) {
  if (c.axial_stress.empty()) throw std::invalid_argument("empty curve");
  return size_t(std::max_element(c.axial_stress.begin(), c.axial_stress.end()) - c.axial_stress.begin());
}

}  // namespace

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  const double d = n * sxx - sx * sx;
  if (x.size() < 2 || d == 0) throw std::invalid_argument("too few points for a fit");
  return (n * sxy - sx * sy) / d;
}

namespace {
double slope(const std::vector<double>& x, const std::vector<double>& y) { return least_squares_slope(x, y); }
}  // namespace

Elastic elastic_properties(const Curve& c, double lo, double hi) {
  const size_t ip = peak_index(c);
  const double peak = c.axial_stress[ip];
  std::vector<double> ea, el, s;
  for (size_t k = 0; k <= ip; ++k)
    if (c.axial_stress[k] >= lo * peak && c.axial_stress[k] <= hi * peak) {
      ea.push_back(c.axial_strain[k]);
      el.push_back(c.lateral_strain[k]);
      s.push_back(c.axial_stress[k]);
    }
  Elastic e;
  e.young_modulus = slope(ea, s);
  e.poisson_ratio = -slope(ea, el);
  e.from = lo * peak;
  e.to = hi * peak;
  e.rule = "least-squares slopes between " + std::to_string(int(lo * 100)) + " % and " + std::to_string(int(hi * 100)) +
           " % of the peak stress, before the peak: E = dσ/dε_axial, ν = −dε_lateral/dε_axial";
  return e;
}

Marked marked_stresses(const Curve& c, const Elastic& e, double tolerance) {
  const size_t ip = peak_index(c);
  Marked m;
  m.peak = c.axial_stress[ip];
  m.peak_strain = c.axial_strain[ip];
  // Crack damage: the volumetric strain (2D: ε_axial + ε_lateral) stops growing and reverses.
  size_t icd = 0;
  for (size_t k = 0; k <= ip; ++k)
    if (c.axial_strain[k] + c.lateral_strain[k] > c.axial_strain[icd] + c.lateral_strain[icd]) icd = k;
  m.sigma_cd = c.axial_stress[icd];
  // Crack closure: the initial part stiffer-going (tangent below 95 % of E) ends.
  size_t icc = 0;
  for (size_t k = 1; k <= ip; ++k) {
    const double de = c.axial_strain[k] - c.axial_strain[k - 1];
    if (de > 0 && (c.axial_stress[k] - c.axial_stress[k - 1]) / de >= 0.95 * e.young_modulus) {
      icc = k - 1;
      break;
    }
  }
  m.sigma_cc = c.axial_stress[icc];
  // Crack volumetric strain: what the elastic response does not explain, ε_v − (1 − ν)·σ/E in 2D.
  std::vector<double> crack(ip + 1);
  for (size_t k = 0; k <= ip; ++k)
    crack[k] = c.axial_strain[k] + c.lateral_strain[k] - (1 - e.poisson_ratio) * c.axial_stress[k] / e.young_modulus;
  // The plateau is the crack volumetric strain's median over the elastic window: a maximum would follow the
  // noise of the first, barely loaded points.
  std::vector<double> window;
  for (size_t k = 0; k <= ip; ++k)
    if (c.axial_stress[k] >= e.from && c.axial_stress[k] <= e.to) window.push_back(crack[k]);
  double plateau;
  if (window.empty()) {
    plateau = *std::max_element(crack.begin(), crack.begin() + long(std::max(icd, icc)) + 1);
  } else {
    std::nth_element(window.begin(), window.begin() + long(window.size() / 2), window.end());
    plateau = window[window.size() / 2];
  }
  const double drop = plateau - crack[ip];
  size_t ici = icc;
  if (drop > 0) {
    // The last point still on the plateau, after which the crack volumetric strain stays below it; crack
    // initiation precedes crack damage, so the search ends at σ_cd.
    for (size_t k = std::max(icd, icc); k > icc; --k)
      if (crack[k] >= plateau - tolerance * drop) {
        ici = k;
        break;
      }
  }
  // No drop below the plateau before the peak: the strain shows no crack initiation (it is reported absent).
  m.sigma_ci_strain = drop > 0 ? c.axial_stress[ici] : -1;
  // From the bonds: the first stress at which breaks exceed 1 % of those at the peak (at least 3).
  if (!c.cracks.empty()) {
    const double threshold = std::max(3.0, 0.01 * c.cracks[ip]);
    for (size_t k = 0; k <= ip; ++k)
      if (c.cracks[k] >= threshold) {
        m.sigma_ci_cracks = c.axial_stress[k];
        break;
      }
  }
  // The stage bound: from the strain when it shows one, else from the bonds.
  if (m.sigma_ci_strain < 0 && m.sigma_ci_cracks >= 0)
    for (size_t k = icc; k <= ip; ++k)
      if (c.axial_stress[k] >= m.sigma_ci_cracks) {
        ici = k;
        break;
      }
  if (ici > icd) ici = icd;
  const double sigma_ci_stage = c.axial_stress[ici];
  auto strain_at = [&](size_t k) { return c.axial_strain[k]; };
  m.stages = {Stage{"crack closure", 0, m.sigma_cc, 0, strain_at(icc)},
              Stage{"linear elastic", m.sigma_cc, sigma_ci_stage, strain_at(icc), strain_at(ici)},
              Stage{"stable crack growth", sigma_ci_stage, m.sigma_cd, strain_at(ici), strain_at(icd)},
              Stage{"unstable crack growth", m.sigma_cd, m.peak, strain_at(icd), strain_at(ip)},
              Stage{"post-peak", m.peak, c.axial_stress.back(), strain_at(ip), c.axial_strain.back()}};
  return m;
}

MohrCoulomb fit_mohr_coulomb(const std::vector<std::pair<double, double>>& pts) {
  if (pts.size() < 2) throw std::invalid_argument("a Mohr–Coulomb fit needs at least two confining stresses");
  std::vector<double> s3, s1;
  for (const auto& [a, b] : pts) s3.push_back(a), s1.push_back(b);
  const double b = slope(s3, s1);
  double mean3 = 0, mean1 = 0;
  for (size_t k = 0; k < pts.size(); ++k) mean3 += s3[k] / double(pts.size()), mean1 += s1[k] / double(pts.size());
  const double a = mean1 - b * mean3;
  double ss_res = 0, ss_tot = 0;
  for (size_t k = 0; k < pts.size(); ++k) {
    ss_res += std::pow(s1[k] - (a + b * s3[k]), 2);
    ss_tot += std::pow(s1[k] - mean1, 2);
  }
  MohrCoulomb mc;
  const double sin_phi = (b - 1) / (b + 1);
  mc.friction_angle = std::asin(std::clamp(sin_phi, -1.0, 1.0));
  mc.cohesion = a * (1 - sin_phi) / (2 * std::cos(mc.friction_angle));
  mc.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1;
  return mc;
}

double brazilian_strength(double load, double diameter, double thickness) {
  return 2 * load / (std::numbers::pi * diameter * thickness);
}

}  // namespace rockdem::analysis
