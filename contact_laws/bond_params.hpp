#pragma once
// Parameters shared by the bond laws: the stiffness pair given directly or from a modulus.
#include "framework/config.hpp"

namespace rockdem {

struct StiffnessPair {
  double kn = 0, ks = 0;
  static void add_params(ParamTable& t, const char* what) {
    t.number("kn", units::stiffness, std::string(what) + " normal stiffness (or give modulus)").optional().above(0);
    t.number("ks", units::stiffness, "shear stiffness (default kn / stiffness_ratio)").optional().above(0);
    t.number("modulus", units::stress, "modulus E: kn = thickness·E").optional().above(0);
    t.number("stiffness_ratio", units::none, "kn / ks").def(2.5).above(0);
  }
  static StiffnessPair parse(const Params& p, double thickness) {
    if (p.has("kn") == p.has("modulus")) p.block().fail("give exactly one of kn (N/m) or modulus (Pa)");
    StiffnessPair s;
    s.kn = p.has("kn") ? p.num("kn") : thickness * p.num("modulus");
    s.ks = p.has("ks") ? p.num("ks") : s.kn / p.num("stiffness_ratio");
    return s;
  }
};

}  // namespace rockdem
