#pragma once
// The ISRM moduli of a compression curve (tangent and secant at 50 % of the peak, the initial tangent), the
// strains and the damage at the points they are read at, the interior E and ν, and the flags a reviewer should
// see before trusting a curve. Pure functions of the curves, tested on synthetic curves.
#include <cmath>
#include <string>
#include <vector>

#include "components/analysis/macro_properties.hpp"

namespace rockdem::analysis {

// The windows, as fractions of the peak stress σ_p (pre-peak points only).
inline constexpr double half_window_from = 0.4, half_window_to = 0.6;        // tangent at 50 %: around its point
inline constexpr double initial_window_from = 0.05, initial_window_to = 0.2;  // initial tangent
// The smoothed tangent (for the flags): least-squares slope over the pre-peak points within this fraction of the
// peak's axial strain on either side.
inline constexpr double tangent_half_width = 0.025;
// second_peak: the smoothed tangent falls below dip_fraction × the initial tangent, then recovers to
// recover_fraction × it, both before the peak and after σ first reaches initial_window_to × σ_p.
inline constexpr double second_peak_dip_fraction = 0.3, second_peak_recover_fraction = 0.5;

struct Moduli {
  double peak = 0;
  size_t peak_index = 0, half_index = 0;  // half: the first pre-peak point with σ ≥ 0.5 σ_p
  double half_strain = std::nan("");      // ε_axial where σ first reaches 0.5 σ_p (interpolated)
  double tangent_half = std::nan("");     // dσ/dε_axial over the contiguous points around it with σ in the half window
  double poisson_tangent_half = std::nan("");  // −dε_lateral/dε_axial over the same points
  double secant_half = std::nan("");      // 0.5 σ_p / half_strain
  double initial_tangent = std::nan("");  // dσ/dε_axial from the first point at 5 % of σ_p to the last before 20 %
  double axial_strain_at_peak = 0, lateral_strain_at_peak = 0;
  double breaks_at_half = std::nan("");   // cumulative breaks at half_index
};

Moduli isrm_moduli(const Curve& c);

// The smoothed tangent dσ/dε_axial at every pre-peak point (NaN where it cannot be fitted).
std::vector<double> smoothed_tangent(const Curve& c);

// The point where the smoothed tangent first fell below second_peak_dip_fraction × the initial tangent, when it
// later recovered (what second_peak flags); −1 when it did not.
long second_peak_dip(const Curve& c, const Moduli& mod);

// "second_peak" (as above) and "zero_width_stage" (a stage whose two bounds are the same curve point: zero
// width in axial strain).
std::vector<std::string> curve_flags(const Curve& c, const Marked& m, const Moduli& mod);

// A peak read from a specimen still in motion is not a strength: "not_quasi_static" when, at the peak, the top
// and bottom platen stresses differ by more than 5 % (their ratio outside 1 ± 0.05) or the kinetic energy
// exceeds 1 % of the strain energy. The 36 compression runs of 2026-12-23 on the Lac du Bonnet specimens
// (disc and rigid-grain sets) peaked at ratios 0.992–1.022 and energy ratios up to 0.0010; the tutorial's
// biaxial tests, loaded as a new user would, at 1.159 (5 MPa) and 1.297 (10 MPa).
inline constexpr double quasi_static_platen_tolerance = 0.05, quasi_static_energy_tolerance = 0.01;
inline bool quasi_static_at_peak(double platen_ratio, double kinetic_to_strain_energy) {
  return std::abs(platen_ratio - 1) <= quasi_static_platen_tolerance && kinetic_to_strain_energy <= quasi_static_energy_tolerance;
}

// E and ν of the interior: its strain (the affine fit) and its Love–Weber stress, their increments over the same
// window as elastic_properties, solved for the 2D isotropic E and ν; throws if either is missing in the window.
Elastic interior_elastic(const Curve& c, double lo, double hi);

}  // namespace rockdem::analysis
