#pragma once
// `parallel_bond`: the bonded-particle model of Potyondy & Cundall (2004). A linear frictional no-tension
// contact acts in parallel with an elastic bond of radius R̄ = λ̄·min(r_i, r_j), area Ā = 2R̄t and inertia
// Ī = (2/3)R̄³t, with stiffnesses per area k̄n = Ē/(r_i + r_j), k̄s = k̄n/κ̄, updated incrementally. The bond
// breaks in tension when σ̄ = −F̄n/Ā + |M̄|R̄/Ī ≥ σ̄_c, else in shear when τ̄ = |F̄s|/Ā ≥ τ̄_c (PC2004) or
// ≥ c̄ − σ̄_n·tan φ̄ (PFC 5); then its force, moment and stiffness vanish and the linear contact stays. It
// never fails in compression.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "contact_laws/admissibility.hpp"
#include "contact_laws/stiffness.hpp"
#include "contact_laws/law.hpp"
#include "contact_laws/strength_scatter.hpp"

namespace rockdem {

struct ParallelBondLaw {
  static std::string name() { return "parallel_bond"; }
  static constexpr const char* summary = "Potyondy & Cundall (2004) parallel bond beside a linear frictional contact";
  static constexpr bool breaks = true;
  static constexpr bool has_bonds = true;

  struct Params {
    StiffnessPair k;  // the linear contact
    double friction = 0, thickness = 1;
    double bond_modulus = 0, bond_stiffness_ratio = 1, radius_multiplier = 1;
    double sigma_c = 0, tau_c = 0, tan_phi = 0;
    bool pfc5 = false;
    StrengthScatter scatter;
  };
  struct State {
    double fn, fs, m;       // totals (linear + bond), for stresses and reports
    double fs_linear;       // shear force of the linear part
    double bfn, bfs, bm;    // bond force (compression positive), shear force, moment
    double status, factor;
  };
  static std::vector<std::string> state_fields() {
    return {"fn", "fs", "m", "fs_linear", "bond_fn", "bond_fs", "bond_m", "status", "factor"};
  }

  static ParamTable table() {
    ParamTable t;
    StiffnessPair::add_params(t, "linear contact");
    t.number("friction", units::none, "friction μ of the linear contact").def(0.5).min(0);
    t.number("bond_modulus", units::stress, "Ē: bond normal stiffness per area k̄n = Ē/(r_i + r_j)").above(0).max(1e14);
    t.number("bond_stiffness_ratio", units::none, "κ̄ = k̄n / k̄s").def(2.5).above(0);
    t.number("radius_multiplier", units::none, "λ̄: bond radius R̄ = λ̄·min(r_i, r_j)").def(1.0).above(0);
    t.number("tensile_strength", units::stress, "σ̄_c").above(0);
    t.number("shear_strength", units::stress, "τ̄_c (pc2004) or the cohesion c̄ (pfc5)").above(0);
    t.choice("shear_criterion", {"pc2004", "pfc5"}, "pc2004: τ̄ ≥ τ̄_c; pfc5: τ̄ ≥ c̄ − σ̄_n·tan φ̄").def("pc2004");
    t.number("bond_friction_angle", units::angle, "pfc5: φ̄").def(0.0).min(0).below(1.5707963267948966);
    StrengthScatter::add_params(t);
    return t;
  }

  static Params parse(const rockdem::Params& p, double thickness) {
    Params out;
    out.k = StiffnessPair::parse(p, thickness);
    out.thickness = thickness;
    out.friction = p.num("friction");
    out.bond_modulus = p.num("bond_modulus");
    out.bond_stiffness_ratio = p.num("bond_stiffness_ratio");
    out.radius_multiplier = p.num("radius_multiplier");
    out.sigma_c = p.num("tensile_strength");
    out.tau_c = p.num("shear_strength");
    out.pfc5 = p.str("shear_criterion") == "pfc5";
    out.tan_phi = std::tan(p.num("bond_friction_angle"));
    out.scatter = StrengthScatter::parse(p);
    return out;
  }

  // Potyondy & Cundall's own definitions: the bond is a piece of cement no wider than the smaller disc
  // (R̄ = λ̄·min(r_i, r_j), 0 < λ̄ ≤ 1), and the linear contact's friction is a rock surface's.
  static std::vector<Violation> admissibility(const Params& p) {
    std::vector<Violation> out;
    if (p.radius_multiplier > 1) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "radius_multiplier %.3g exceeds 1: the bond wider than the smaller disc (Potyondy & Cundall 2004: 0 < λ̄ ≤ 1)",
                    p.radius_multiplier);
      out.push_back({"radius_multiplier", buf});
    }
    admissible::check_friction(out, "friction", p.friction);
    return out;
  }

  struct Geometry {
    double radius, area, inertia, kn_area, ks_area;
  };
  static Geometry geometry(const Params& p, double ri, double rj) {
    const double r = p.radius_multiplier * (rj > 0 ? std::min(ri, rj) : ri);
    const double kn = p.bond_modulus / (ri + (rj > 0 ? rj : ri));
    return {r, 2 * r * p.thickness, 2.0 / 3.0 * r * r * r * p.thickness, kn, kn / p.bond_stiffness_ratio};
  }

  static bool needs_rotation(const Params&) { return true; }
  static bool acts_apart(const State& s) { return int(s.status) == bonded; }
  static void separate(State& s) { s = State{0, 0, 0, 0, 0, 0, 0, unbonded, 1}; }
  static double normal_stiffness(const Params& p, const ContactKinematics&) { return p.k.kn; }
  static double max_normal_stiffness(const Params& p, double ri, double rj) {
    return p.k.kn + geometry(p, ri, rj).kn_area * geometry(p, ri, rj).area;
  }
  static double max_shear_stiffness(const Params& p, double ri, double rj) {
    return p.k.ks + geometry(p, ri, rj).ks_area * geometry(p, ri, rj).area;
  }
  static double max_rotational_stiffness(const Params& p, double rbar) {
    const Geometry g = geometry(p, rbar, rbar);
    return g.kn_area * g.inertia;
  }
  static double moment_of(const State& s) { return s.m; }
  static int status_of(const State& s) { return int(s.status); }

  static void make_bond(State& s, double, double factor) {
    const double fs_linear = s.fs_linear;
    s = State{s.fn, s.fs, 0, fs_linear, 0, 0, 0, bonded, factor};
  }

  static ContactForce force(const ContactKinematics& k, State& s, const Params& p) {
    double fn_lin = 0, fs_lin = 0;
    if (k.overlap > 0) {
      fn_lin = p.k.kn * k.overlap;
      const double cap = p.friction * fn_lin;
      fs_lin = std::clamp(s.fs_linear - p.k.ks * k.vs * k.dt, -cap, cap);
    }
    s.fs_linear = fs_lin;
    ContactForce out;
    if (int(s.status) == bonded) {
      const Geometry g = geometry(p, k.ri, k.rj);
      s.bfn -= g.kn_area * g.area * k.vn * k.dt;
      s.bfs -= g.ks_area * g.area * k.vs * k.dt;
      s.bm -= g.kn_area * g.inertia * k.omega_rel * k.dt;
      const double sigma = -s.bfn / g.area + std::abs(s.bm) * g.radius / g.inertia;
      const double tau = std::abs(s.bfs) / g.area;
      const double sigma_n = -s.bfn / g.area;  // tension positive
      const double tau_c = p.pfc5 ? std::max(0.0, p.tau_c * s.factor - sigma_n * p.tan_phi) : p.tau_c * s.factor;
      BreakMode mode = BreakMode::none;
      if (sigma >= p.sigma_c * s.factor) mode = BreakMode::tension;
      else if (tau >= tau_c) mode = BreakMode::shear;
      if (mode != BreakMode::none) {
        out.broke = mode;
        out.break_fn = s.bfn;
        out.break_fs = s.bfs;
        out.break_moment = s.bm;
        out.released = 0.5 * s.bfn * s.bfn / (g.kn_area * g.area) + 0.5 * s.bfs * s.bfs / (g.ks_area * g.area) +
                       0.5 * s.bm * s.bm / (g.kn_area * g.inertia);
        s.bfn = s.bfs = s.bm = 0;
        s.status = broken;
      }
    }
    s.fn = fn_lin + s.bfn;
    s.fs = fs_lin + s.bfs;
    s.m = s.bm;
    out.fn = s.fn;
    out.fs = s.fs;
    out.moment = s.m;
    return out;
  }

  // Linear part ½kn·δ² + ½F_s²/ks; bond ½F̄n²/(k̄n·Ā) + ½F̄s²/(k̄s·Ā) + ½M̄²/(k̄n·Ī) (contact_laws/README.md, "parallel_bond").
  static double strain_energy(const State& s, const ContactKinematics& k, const Params& p) {
    double e = 0;
    if (k.overlap > 0) e += 0.5 * p.k.kn * k.overlap * k.overlap + 0.5 * s.fs_linear * s.fs_linear / p.k.ks;
    if (int(s.status) == bonded) {
      const Geometry g = geometry(p, k.ri, k.rj);
      e += 0.5 * s.bfn * s.bfn / (g.kn_area * g.area) + 0.5 * s.bfs * s.bfs / (g.ks_area * g.area) +
           0.5 * s.bm * s.bm / (g.kn_area * g.inertia);
    }
    return e;
  }
};

}  // namespace rockdem
