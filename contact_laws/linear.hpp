#pragma once
// `linear`: linear normal spring (no tension) with an incremental shear spring capped by Coulomb friction,
// optional viscous dashpots (MODEL.md, "Unbonded contact"). The friction cap applies to the spring force;
// the dashpot force is added beside it, as in PFC's linear model.
#include <algorithm>
#include <cmath>

#include "contact_laws/law.hpp"
#include "framework/config.hpp"

namespace rockdem {

struct LinearLaw {
  static constexpr const char* name = "linear";
  static constexpr const char* summary = "linear spring, no tension, Coulomb friction, optional dashpots";

  struct Params {
    double kn = 0, ks = 0, friction = 0;
    // Dashpot coefficients: c = ratio·2√(m_eff·k) or c = gamma·m_eff (LAMMPS gran/hooke form).
    double damping_ratio_n = 0, damping_ratio_s = 0, gamma_n = 0, gamma_s = 0;
    bool dashpots = false;
    bool dashpot_tension = true;  // false: the total normal force is clipped at zero (no sticking)
  };

  struct State {
    double fn;  // total normal force last step (spring + dashpot), kept for stresses and energy
    double fs;  // shear force along s: spring part, carried from step to step
  };
  static constexpr const char* state_fields[] = {"fn", "fs"};

  static ParamTable table() {
    ParamTable t;
    t.number("kn", units::stiffness, "normal stiffness (or give modulus)").optional().above(0);
    t.number("ks", units::stiffness, "shear stiffness (default kn / stiffness_ratio)").optional().min(0);
    t.number("modulus", units::stress, "contact modulus E_c: kn = thickness·E_c").optional().above(0);
    t.number("stiffness_ratio", units::none, "kn / ks").def(2.5).above(0);
    t.number("friction", units::none, "Coulomb friction coefficient μ").def(0.5).min(0);
    t.number("damping_ratio_n", units::none, "normal dashpot, fraction of critical").def(0.0).min(0).below(1);
    t.number("damping_ratio_s", units::none, "shear dashpot, fraction of critical").def(0.0).min(0).below(1);
    t.number("gamma_n", units::rate, "normal dashpot as c = γn·m_eff (LAMMPS form)").def(0.0).min(0);
    t.number("gamma_s", units::rate, "shear dashpot as c = γs·m_eff (LAMMPS form)").def(0.0).min(0);
    t.boolean("dashpot_tension", "the dashpot may pull (total normal force below zero)").def(true);
    return t;
  }

  static Params parse(const rockdem::Params& p, double thickness) {
    Params out;
    if (p.has("kn") == p.has("modulus"))
      p.block().fail("give exactly one of kn (N/m) or modulus (Pa)");
    out.kn = p.has("kn") ? p.num("kn") : thickness * p.num("modulus");
    out.ks = p.has("ks") ? p.num("ks") : out.kn / p.num("stiffness_ratio");
    out.friction = p.num("friction");
    out.damping_ratio_n = p.num("damping_ratio_n");
    out.damping_ratio_s = p.num("damping_ratio_s");
    out.gamma_n = p.num("gamma_n");
    out.gamma_s = p.num("gamma_s");
    if ((out.damping_ratio_n > 0 || out.damping_ratio_s > 0) && (out.gamma_n > 0 || out.gamma_s > 0))
      p.node("gamma_n").fail("give dashpots either as damping ratios or as gamma, not both");
    out.dashpots = out.damping_ratio_n > 0 || out.damping_ratio_s > 0 || out.gamma_n > 0 || out.gamma_s > 0;
    out.dashpot_tension = p.flag("dashpot_tension");
    return out;
  }

  static bool needs_rotation(const Params& p) { return p.friction > 0; }
  static bool acts_apart(const State&) { return false; }
  static void separate(State& s) { s = State{0, 0}; }
  static double normal_stiffness(const Params& p, const ContactKinematics&) { return p.kn; }
  static double max_normal_stiffness(const Params& p, double, double) { return p.kn; }
  static double max_shear_stiffness(const Params& p, double, double) { return p.ks; }

  static ContactForce force(const ContactKinematics& k, State& s, const Params& p) {
    double fn_spring = p.kn * k.overlap;
    double fs = s.fs - p.ks * k.vs * k.dt;
    double cap = p.friction * fn_spring;
    fs = std::clamp(fs, -cap, cap);
    s.fs = fs;
    double fn = fn_spring;
    if (p.dashpots) {
      double meff = k.effective_mass();
      double cn = p.gamma_n > 0 ? p.gamma_n * meff : 2 * p.damping_ratio_n * std::sqrt(meff * p.kn);
      double cs = p.gamma_s > 0 ? p.gamma_s * meff : 2 * p.damping_ratio_s * std::sqrt(meff * p.ks);
      fn -= cn * k.vn;
      if (!p.dashpot_tension) fn = std::max(fn, 0.0);
      fs -= cs * k.vs;
    }
    s.fn = fn;
    return {fn, fs, 0.0};
  }

  static double strain_energy(const State& s, const ContactKinematics& k, const Params& p) {
    double e = 0.5 * p.kn * k.overlap * k.overlap;
    if (p.ks > 0) e += 0.5 * s.fs * s.fs / p.ks;
    return e;
  }
};

}  // namespace rockdem
