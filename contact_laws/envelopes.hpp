#pragma once
// Strength envelopes of the Jiang bond: the shear strength as a function of the normal force. A swappable part
// (contact_laws/README.md, section 3.3): `log` is our specification of the 2015 paper's normal-force dependence;
// `thin` and `teardrop` are the two shapes the rod tests describe (a thin bond strengthening with the normal
// force; a thick bond strengthening, then weakening towards crushing); `mohr_coulomb` (with its tension
// cut-off at −R_t) and `constant` let a comparison isolate what the normal-force dependence does.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace rockdem {

enum class EnvelopeKind { log, thin, teardrop, mohr_coulomb, constant };

struct Envelope {
  EnvelopeKind kind = EnvelopeKind::log;
  double tan_phi = 0;   // mohr_coulomb: bond friction angle
  double peak = 0.3;    // teardrop: χ of the peak
  double exponent = 0;  // teardrop: b = (1 − peak)/peak, set by set_peak
  double scale = 0;     // teardrop: 1/(χ_p·(1 − χ_p)^b), once per law rather than per contact and step

  void set_peak(double chi_peak) {
    peak = chi_peak;
    exponent = (1 - chi_peak) / chi_peak;
    scale = 1 / (chi_peak * std::pow(1 - chi_peak, exponent));
  }

  // g(χ) = e·χ·ln(1/χ), χ = (F_n + R_t)/(R_c + R_t): zero at F_n = −R_t and at F_n = R_c, peak 1 at χ = 1/e.
  static double log_shape(double chi) {
    if (chi <= 0 || chi >= 1) return 0;
    return std::numbers::e * chi * std::log(1 / chi);
  }
  // h(χ) = χ·(1 − χ)^b / (χ_p·(1 − χ_p)^b), b = (1 − χ_p)/χ_p: a finite slope at the tensile end, the peak 1 at
  // χ_p, zero at crushing.
  double teardrop_shape(double chi) const {
    if (chi <= 0 || chi >= 1) return 0;
    return scale * chi * std::pow(1 - chi, exponent);
  }

  // A value never above shear(), cheaper to compute. For `log`, ln(1/χ) = −ln(1 − y) ≥ y + y²/2 + y³/3 with
  // y = 1 − χ (the first terms of a series of positive terms), less a relative margin far wider than the
  // rounding of the logarithm (0 very near crushing, where that rounding is no longer small against y). A bonded
  // contact whose shear force is below it cannot break in shear, so the law skips the logarithm for it (most
  // bonds, most steps) with the same result. For the other shapes the bound is the strength itself (cheap, or
  // no simple bound: teardrop's power).
  double shear_lower_bound(double fn, double rt, double rc, double rs) const {
    if (kind != EnvelopeKind::log) return shear(fn, rt, rc, rs);
    if (fn <= -rt || fn >= rc) return 0;
    const double chi = (fn + rt) / (rc + rt), y = 1 - chi;
    if (y < 1e-4) return 0;
    return (1 - 1e-9) * rs * std::numbers::e * chi * (y * (1 + y * (0.5 + y * (1.0 / 3))));
  }

  // Shear strength for normal force fn (compression positive). rs: the peak (log, teardrop), the strength
  // at F_n = 0 (thin), the strength (constant) or the cohesion force c_b·B·t (mohr_coulomb).
  double shear(double fn, double rt, double rc, double rs) const {
    if (fn <= -rt || fn >= rc) return 0;
    switch (kind) {
      case EnvelopeKind::log: return rs * log_shape((fn + rt) / (rc + rt));
      case EnvelopeKind::thin: return rs * std::sqrt((fn + rt) / rt);
      case EnvelopeKind::teardrop: return rs * teardrop_shape((fn + rt) / (rc + rt));
      case EnvelopeKind::mohr_coulomb: return std::clamp(rs + fn * tan_phi, 0.0, rc);
      default: return rs;
    }
  }
};

}  // namespace rockdem
