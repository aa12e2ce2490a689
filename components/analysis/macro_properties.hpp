#pragma once
// Macro properties from a compression test's curves (compression positive): elastic constants, the marked
// stresses of Martin (1993) and Eberhardt et al. (1998), the five stages, Mohr–Coulomb from a series of
// biaxial peaks, and the Brazilian strength. Pure functions of the curves, tested on synthetic curves.
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace rockdem::analysis {

struct Curve {
  std::vector<double> axial_strain, lateral_strain, axial_stress;  // compression positive (lateral: expansion < 0)
  std::vector<double> cracks;                                      // cumulative bond breaks (may be empty)
  // The interior strain (affine fit to the discs away from the boundaries; may be empty), compression positive.
  std::vector<double> interior_axial_strain, interior_lateral_strain;
  // The Love–Weber stress of the same interior discs (may be empty), compression positive.
  std::vector<double> interior_axial_stress, interior_lateral_stress;
};

// The least-squares slope dy/dx (throws with fewer than two distinct x).
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

struct Elastic {
  double young_modulus = 0, poisson_ratio = 0;
  double from = 0, to = 0;  // the stress window of the fit
  std::string rule;         // how they were found, for the report
};

// Least-squares slopes over the pre-peak points whose stress lies in [lo, hi] × peak:
// E = dσ/dε_axial, ν = −dε_lateral/dε_axial.
Elastic elastic_properties(const Curve& c, double lo = 0.4, double hi = 0.6);

struct Stage {
  std::string name;
  double stress_from, stress_to, strain_from, strain_to;
};

struct Marked {
  double peak = 0, peak_strain = 0;
  double sigma_cc = 0;          // crack closure: end of the initial stiffening (tangent modulus reaches 95 % of E)
  double sigma_ci_strain = -1;  // crack initiation: the crack volumetric strain leaves its plateau (its median over the elastic window); −1: not seen
  double sigma_ci_cracks = -1;  // crack initiation from the onset of sustained bond breakage (−1: no crack data)
  double sigma_cd = 0;          // crack damage: reversal of the volumetric strain
  std::array<Stage, 5> stages;
};

// `tolerance`: departure of the crack volumetric strain from its plateau, as a fraction of its drop by the peak.
Marked marked_stresses(const Curve& c, const Elastic& e, double tolerance = 0.01);

struct MohrCoulomb {
  double friction_angle = 0;  // rad
  double cohesion = 0;        // Pa
  double r2 = 0;              // of the fit σ1 = a + b·σ3
};

// Least squares through (σ3, σ1) peak pairs: sin φ = (b − 1)/(b + 1), c = a·(1 − sin φ)/(2 cos φ).
MohrCoulomb fit_mohr_coulomb(const std::vector<std::pair<double, double>>& confining_and_peak);

// Brazilian (indirect) tensile strength of a disc of diameter D and thickness t at failure load P: 2P/(πDt).
double brazilian_strength(double load, double diameter, double thickness);

}  // namespace rockdem::analysis
