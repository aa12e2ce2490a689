#pragma once
// What is drawn per pair when bonds are made, from the run's seed (so the same scenario gives the same bonds):
// whether the pair is bonded at all (`unbonded_fraction`, a property of the material: the share of grain
// contacts without cement), and a strength factor with mean 1 that multiplies a bond's strengths (`none`
// draws nothing).
#include <cmath>
#include <string>

#include "framework/config.hpp"
#include "framework/random.hpp"

namespace rockdem {

struct StrengthScatter {
  enum Kind { none, normal, weibull } kind = none;
  double cv = 0;               // normal: coefficient of variation (sd / mean), truncated at zero
  double weibull_modulus = 0;  // weibull: shape m; scale chosen so the mean factor is 1
  double unbonded_fraction = 0;  // share of the pairs a bond installer selects that stay unbonded

  static void add_params(ParamTable& t) {
    t.choice("strength_scatter", {"none", "normal", "weibull"}, "per-bond scatter of the strengths").def("none");
    t.number("scatter_cv", units::none, "normal: coefficient of variation of the strengths").def(0.0).min(0);
    t.number("weibull_modulus", units::none, "weibull: shape parameter m").def(5.0).above(0);
    t.number("unbonded_fraction", units::none, "share of the touching pairs left unbonded at installation (frictional contacts), drawn per pair").def(0.0).min(0).below(1);
  }
  static StrengthScatter parse(const Params& p) {
    StrengthScatter s;
    const std::string& k = p.str("strength_scatter");
    s.kind = k == "normal" ? normal : (k == "weibull" ? weibull : none);
    s.cv = p.num("scatter_cv");
    s.weibull_modulus = p.num("weibull_modulus");
    s.unbonded_fraction = p.num("unbonded_fraction");
    if (s.kind == normal && s.cv <= 0) p.node("scatter_cv").fail("a normal scatter needs scatter_cv > 0");
    return s;
  }

  double draw(Random& rng) const {
    if (kind == none) return 1.0;  // constant strengths draw nothing
    switch (kind) {
      case normal:
        for (;;) {  // Box–Muller, redrawn until positive (truncation at zero)
          double u1 = rng.uniform(), u2 = rng.uniform();
          if (u1 <= 0) continue;
          double z = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
          double f = 1 + cv * z;
          if (f > 0) return f;
        }
      case weibull: {
        double u = rng.uniform();
        double scale = 1.0 / std::tgamma(1 + 1 / weibull_modulus);
        return scale * std::pow(-std::log(1 - u), 1 / weibull_modulus);
      }
      default: return 1.0;
    }
  }
};

}  // namespace rockdem
