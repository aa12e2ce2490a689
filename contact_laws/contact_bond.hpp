#pragma once
// `contact_bond`: PFC's linear contact bond. While bonded the linear springs carry tension and do not slip,
// and there is no moment; the bond breaks when the tensile normal force reaches F_c^n or the shear force
// reaches F_c^s, after which the contact is linear, no tension, with Coulomb friction.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "contact_laws/admissibility.hpp"
#include "contact_laws/stiffness.hpp"
#include "contact_laws/law.hpp"
#include "contact_laws/strength_scatter.hpp"

namespace rockdem {

struct ContactBondLaw {
  static std::string name() { return "contact_bond"; }
  static constexpr const char* summary = "PFC linear contact bond: tension and no slip until force strengths are reached";
  static constexpr bool breaks = true;
  static constexpr bool has_bonds = true;

  struct Params {
    StiffnessPair k;
    double friction = 0, normal_strength = 0, shear_strength = 0;
    StrengthScatter scatter;
  };
  struct State {
    double fn, fs, status, factor;
  };
  static std::vector<std::string> state_fields() { return {"fn", "fs", "status", "factor"}; }

  static ParamTable table() {
    ParamTable t;
    StiffnessPair::add_params(t, "contact");
    t.number("friction", units::none, "friction μ after breakage (and of unbonded contacts)").def(0.5).min(0);
    t.number("normal_strength", units::force, "F_c^n: tensile force that breaks the bond").above(0);
    t.number("shear_strength", units::force, "F_c^s: shear force that breaks the bond").above(0);
    StrengthScatter::add_params(t);
    return t;
  }
  static Params parse(const rockdem::Params& p, double thickness) {
    Params out;
    out.k = StiffnessPair::parse(p, thickness);
    out.friction = p.num("friction");
    out.normal_strength = p.num("normal_strength");
    out.shear_strength = p.num("shear_strength");
    out.scatter = StrengthScatter::parse(p);
    return out;
  }

  // A point bond has no width, so only the residual friction is bounded.
  static std::vector<Violation> admissibility(const Params& p) {
    std::vector<Violation> out;
    admissible::check_friction(out, "friction", p.friction);
    return out;
  }

  static bool needs_rotation(const Params&) { return true; }
  static bool acts_apart(const State& s) { return int(s.status) == bonded; }
  static void separate(State& s) { s = State{0, 0, unbonded, 1}; }
  static double normal_stiffness(const Params& p, const ContactKinematics&) { return p.k.kn; }
  static double max_normal_stiffness(const Params& p, double, double) { return p.k.kn; }
  static double max_shear_stiffness(const Params& p, double, double) { return p.k.ks; }
  static double max_rotational_stiffness(const Params&, double) { return 0; }
  static double moment_of(const State&) { return 0; }
  static int status_of(const State& s) { return int(s.status); }
  static void make_bond(State& s, double, double factor) { s = State{s.fn, s.fs, bonded, factor}; }

  static ContactForce force(const ContactKinematics& k, State& s, const Params& p) {
    ContactForce out;
    double fs = s.fs - p.k.ks * k.vs * k.dt;
    if (int(s.status) == bonded) {
      const double fn = p.k.kn * k.overlap;
      BreakMode mode = BreakMode::none;
      if (-fn >= p.normal_strength * s.factor) mode = BreakMode::tension;
      else if (std::abs(fs) >= p.shear_strength * s.factor) mode = BreakMode::shear;
      if (mode == BreakMode::none) {
        s.fn = fn;
        s.fs = fs;
        return {fn, fs, 0};
      }
      out.broke = mode;
      out.break_fn = fn;
      out.break_fs = fs;
      s.status = broken;
    }
    const double fn = p.k.kn * std::max(0.0, k.overlap);
    fs = std::clamp(fs, -p.friction * fn, p.friction * fn);
    s.fn = fn;
    s.fs = fs;
    out.fn = fn;
    out.fs = fs;
    if (out.broke != BreakMode::none)
      out.released = 0.5 * (out.break_fn * out.break_fn - fn * fn) / p.k.kn + 0.5 * (out.break_fs * out.break_fs - fs * fs) / p.k.ks;
    return out;
  }

  static double strain_energy(const State& s, const ContactKinematics&, const Params& p) {
    return 0.5 * s.fn * s.fn / p.k.kn + 0.5 * s.fs * s.fs / p.k.ks;
  }
};

}  // namespace rockdem
