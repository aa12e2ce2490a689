#include "components/analysis/moduli.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockdem::analysis {

namespace {

// A slope over the points [from, to], NaN if it cannot be fitted.
double slope_over(const std::vector<double>& x, const std::vector<double>& y, size_t from, size_t to) {
  if (to < from + 1) return std::nan("");
  try {
    return least_squares_slope(std::vector<double>(x.begin() + long(from), x.begin() + long(to) + 1),
                               std::vector<double>(y.begin() + long(from), y.begin() + long(to) + 1));
  } catch (const std::invalid_argument&) {
    return std::nan("");
  }
}

}  // namespace

Moduli isrm_moduli(const Curve& c) {
  if (c.axial_stress.empty()) throw std::invalid_argument("empty curve");
  const std::vector<double>& s = c.axial_stress;
  const std::vector<double>& ea = c.axial_strain;
  Moduli m;
  m.peak_index = size_t(std::max_element(s.begin(), s.end()) - s.begin());
  const size_t ip = m.peak_index;
  m.peak = s[ip];
  m.axial_strain_at_peak = ea[ip];
  m.lateral_strain_at_peak = c.lateral_strain[ip];
  const double half = 0.5 * m.peak;
  size_t ih = 0;
  while (ih < ip && s[ih] < half) ++ih;
  m.half_index = ih;
  // The axial strain at exactly half the peak, between the last point below it and the first at or above it.
  if (ih == 0 || s[ih] == s[ih - 1]) m.half_strain = ea[ih];
  else m.half_strain = ea[ih - 1] + (half - s[ih - 1]) / (s[ih] - s[ih - 1]) * (ea[ih] - ea[ih - 1]);
  if (m.half_strain > 0) m.secant_half = half / m.half_strain;
  // Tangent at 50 %: the contiguous pre-peak points around ih with σ in the half window (at least ih ± 1).
  size_t a = ih, b = ih;
  while (a > 0 && s[a - 1] >= half_window_from * m.peak) --a;
  while (b < ip && s[b + 1] <= half_window_to * m.peak) ++b;
  if (b - a < 2) a = ih > 0 ? ih - 1 : 0, b = std::min(ip, ih + 1);
  m.tangent_half = slope_over(ea, s, a, b);
  m.poisson_tangent_half = -slope_over(ea, c.lateral_strain, a, b);
  // Initial tangent: from the first point at initial_window_from × σ_p to the last before σ first exceeds
  // initial_window_to × σ_p.
  size_t i0 = 0;
  while (i0 < ip && s[i0] < initial_window_from * m.peak) ++i0;
  size_t i1 = i0;
  while (i1 < ip && s[i1 + 1] <= initial_window_to * m.peak) ++i1;
  if (i1 == i0 && i1 < ip) ++i1;  // a coarse curve: at least two points
  m.initial_tangent = slope_over(ea, s, i0, i1);
  if (!c.cracks.empty()) m.breaks_at_half = c.cracks[ih];
  return m;
}

std::vector<double> smoothed_tangent(const Curve& c) {
  const std::vector<double>& s = c.axial_stress;
  const std::vector<double>& ea = c.axial_strain;
  const size_t ip = size_t(std::max_element(s.begin(), s.end()) - s.begin());
  const double h = tangent_half_width * std::abs(ea[ip]);
  std::vector<double> t(ip + 1, std::nan(""));
  size_t a = 0, b = 0;  // the window [a, b] of points within h of ε_k (strain grows along the pre-peak curve)
  for (size_t k = 0; k <= ip; ++k) {
    while (a < k && ea[a] < ea[k] - h) ++a;
    b = std::max(b, k);
    while (b < ip && ea[b + 1] <= ea[k] + h) ++b;
    size_t lo = a, hi = b;
    if (hi - lo < 2) lo = k > 0 ? k - 1 : 0, hi = std::min(ip, k + 1);  // at least three points where there are
    t[k] = slope_over(ea, s, lo, hi);
  }
  return t;
}

long second_peak_dip(const Curve& c, const Moduli& mod) {
  const double e0 = mod.initial_tangent;
  if (!std::isfinite(e0) || e0 <= 0) return -1;
  const std::vector<double> t = smoothed_tangent(c);
  size_t k = 0;
  while (k < mod.peak_index && c.axial_stress[k] < initial_window_to * mod.peak) ++k;
  long dip = -1;
  for (; k <= mod.peak_index; ++k) {
    if (!std::isfinite(t[k])) continue;
    if (t[k] < second_peak_dip_fraction * e0) {
      if (dip < 0) dip = long(k);
    } else if (dip >= 0 && t[k] >= second_peak_recover_fraction * e0) {
      return dip;
    }
  }
  return -1;
}

std::vector<std::string> curve_flags(const Curve& c, const Marked& mk, const Moduli& mod) {
  std::vector<std::string> flags;
  if (second_peak_dip(c, mod) >= 0) flags.push_back("second_peak");
  for (const Stage& st : mk.stages)
    if (st.strain_to == st.strain_from) {
      flags.push_back("zero_width_stage");
      break;
    }
  return flags;
}

Elastic interior_elastic(const Curve& c, double lo, double hi) {
  const size_t n = c.axial_stress.size();
  if (c.interior_axial_strain.size() != n || c.interior_lateral_strain.size() != n || c.interior_axial_stress.size() != n ||
      c.interior_lateral_stress.size() != n)
    throw std::invalid_argument("no interior strain and stress");
  const size_t ip = size_t(std::max_element(c.axial_stress.begin(), c.axial_stress.end()) - c.axial_stress.begin());
  const double peak = c.axial_stress[ip];
  // The window's points by the boundary stress, as elastic_properties picks them; each interior quantity's
  // slope against that stress, so that the isotropic relations hold between the slopes.
  std::vector<double> s, ea, el, sa, sl;
  for (size_t k = 0; k <= ip; ++k) {
    if (c.axial_stress[k] < lo * peak || c.axial_stress[k] > hi * peak) continue;
    const double v[4] = {c.interior_axial_strain[k], c.interior_lateral_strain[k], c.interior_axial_stress[k], c.interior_lateral_stress[k]};
    for (double x : v)
      if (!std::isfinite(x)) throw std::invalid_argument("the interior strain and stress are not measured at every point of the window");
    s.push_back(c.axial_stress[k]), ea.push_back(v[0]), el.push_back(v[1]), sa.push_back(v[2]), sl.push_back(v[3]);
  }
  const double dea = least_squares_slope(s, ea), del = least_squares_slope(s, el);
  const double dsa = least_squares_slope(s, sa), dsl = least_squares_slope(s, sl);
  // 2D isotropic elasticity, compression positive: ε_a = (σ_a − ν·σ_l)/E, ε_l = (σ_l − ν·σ_a)/E, solved for E
  // and ν from the increments.
  const double det = dea * dsa - dsl * del;
  if (!(std::abs(det) > 0)) throw std::invalid_argument("the interior increments do not determine E and ν");
  Elastic e;
  e.young_modulus = (dsa * dsa - dsl * dsl) / det;
  e.poisson_ratio = (dea * dsl - del * dsa) / det;
  e.from = lo * peak;
  e.to = hi * peak;
  e.rule = "the interior discs' strain (affine fit) and Love–Weber stress, increments between " + std::to_string(int(lo * 100)) +
           " % and " + std::to_string(int(hi * 100)) +
           " % of the peak: ε_a = (σ_a − ν·σ_l)/E, ε_l = (σ_l − ν·σ_a)/E";
  return e;
}

}  // namespace rockdem::analysis
