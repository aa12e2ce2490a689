#pragma once
// `jiang_bond`: the normal-force-dependent bond of Jiang, Chen & Crosta (2015) as contact_laws/README.md specifies it. One
// set of springs (kn, ks, k_m = kn·B²/12, B = λ·r̄) carries the contact before and after breakage; only the
// strengths change. Bonded: tension and compression, F_n = kn·(δ − δ₀) from the moment the bond was made
// (stress-free then), incremental shear force and moment. Strengths R_t = σ_t·B·t, R_c = σ_c·B·t, R_s(F_n)
// from a swappable envelope, and R_r(F_n) = ρ_r·M_p(F_n), a fraction of the strip's fully plastic moment
// (or, outside the admissible bound, ρ_r·B·R_s(F_n)). After breakage: no tension, |F_s| ≤ μ·F_n,
// |M| ≤ ζ·F_n·B/6; a broken bond never heals.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "contact_laws/admissibility.hpp"
#include "contact_laws/stiffness.hpp"
#include "contact_laws/envelopes.hpp"
#include "contact_laws/law.hpp"
#include "contact_laws/strength_scatter.hpp"

namespace rockdem {

struct JiangBondLaw {
  static std::string name() { return "jiang_bond"; }
  static constexpr const char* summary = "Jiang–Chen–Crosta bond: shear and rolling strengths depend on the normal force";
  static constexpr bool breaks = true;
  static constexpr bool has_bonds = true;

  struct Params {
    StiffnessPair k;
    double width_factor = 1, thickness = 1;
    double sigma_t = 0, sigma_c = 0, tau = 0, rolling_factor = 0;
    Envelope envelope;
    bool plastic_rolling = true;  // R_r = ρ_r·M_p(F_n); false: ρ_r·B·R_s(F_n)
    bool elliptic = false;
    double friction = 0, rolling_residual = 0;
    StrengthScatter scatter;
  };
  struct State {
    double fn, fs, m;
    double delta0;  // overlap when the bond was made: the bond is stress-free there
    double status;  // BondStatus
    double factor;  // strength scatter factor (1 without scatter)
  };
  static std::vector<std::string> state_fields() { return {"fn", "fs", "m", "delta0", "status", "factor"}; }

  static ParamTable table() {
    ParamTable t;
    StiffnessPair::add_params(t, "bond");
    t.number("width_factor", units::none, "bond width B = λ·r̄").def(1.0).above(0);
    t.number("tensile_strength", units::stress, "σ_t: R_t = σ_t·B·t").above(0);
    t.number("compressive_strength", units::stress, "σ_c: R_c = σ_c·B·t").above(0);
    t.number("shear_strength", units::stress, "τ: R_s,max = τ·B·t (log: the peak; constant: the strength; mohr_coulomb: the cohesion)").above(0);
    t.number("rolling_factor", units::none, "ρ_r: R_r = ρ_r·M_p(F_n) (plastic, admissible for ρ_r ≤ 1) or ρ_r·B·R_s (shear_proportional)").def(1.0 / 3).above(0);
    t.choice("rolling_strength", {"plastic", "shear_proportional"}, "R_r as a fraction of the strip's fully plastic moment, or proportional to R_s").def("plastic");
    t.choice("envelope", {"log", "thin", "teardrop", "mohr_coulomb", "constant"}, "how R_s depends on the normal force").def("log");
    t.number("bond_friction_angle", units::angle, "mohr_coulomb: φ_b of R_s = c_b·B·t + F_n·tan φ_b").def(0.5235987755982988).min(0).below(1.5707963267948966);
    t.number("envelope_peak", units::none, "teardrop: χ = (F_n + R_t)/(R_c + R_t) where R_s peaks").def(0.3).above(0).below(1);
    t.choice("interaction", {"independent", "elliptic"}, "shear and rolling break separately, or when (F_s/R_s)² + (M/R_r)² ≥ 1").def("independent");
    t.number("friction", units::none, "residual friction μ after breakage (and of unbonded contacts)").def(0.5).min(0);
    t.number("rolling_residual", units::none, "ζ: residual |M| ≤ ζ·F_n·B/6").def(1.0).min(0);
    StrengthScatter::add_params(t);
    return t;
  }

  static Params parse(const rockdem::Params& p, double thickness) {
    Params out;
    out.k = StiffnessPair::parse(p, thickness);
    out.thickness = thickness;
    out.width_factor = p.num("width_factor");
    out.sigma_t = p.num("tensile_strength");
    out.sigma_c = p.num("compressive_strength");
    out.tau = p.num("shear_strength");
    out.rolling_factor = p.num("rolling_factor");
    const std::string& env = p.str("envelope");
    out.envelope.kind = env == "log"            ? EnvelopeKind::log
                        : env == "thin"         ? EnvelopeKind::thin
                        : env == "teardrop"     ? EnvelopeKind::teardrop
                        : env == "mohr_coulomb" ? EnvelopeKind::mohr_coulomb
                                                : EnvelopeKind::constant;
    out.envelope.tan_phi = std::tan(p.num("bond_friction_angle"));
    out.envelope.set_peak(p.num("envelope_peak"));
    out.plastic_rolling = p.str("rolling_strength") == "plastic";
    out.elliptic = p.str("interaction") == "elliptic";
    out.friction = p.num("friction");
    out.rolling_residual = p.num("rolling_residual");
    out.scatter = StrengthScatter::parse(p);
    return out;
  }

  // R_r(F_n): ρ_r·M_p(F_n) with M_p = (F_n + R_t)·(B − a)/2, a/B = (F_n + R_t)/(R_c + R_t) (README 4), or ρ_r·B·R_s.
  static double rolling_strength(const Params& p, double fn, double rt, double rc, double rs, double b) {
    if (!p.plastic_rolling) return p.rolling_factor * b * rs;
    const double chi = (fn + rt) / (rc + rt);
    return p.rolling_factor * (fn + rt) * b * (1 - chi) / 2;
  }

  // Every bound of contact_laws/README.md section 4 this set breaks. The ratios do not depend on B, t or the
  // scatter factor (which scales every strength of a bond alike), so one check covers every bond.
  static std::vector<Violation> admissibility(const Params& p) {
    std::vector<Violation> out;
    char buf[400];
    if (p.width_factor > 1) {
      std::snprintf(buf, sizeof buf, "width_factor %.3g exceeds 1: B = λ·r̄ wider than r̄ can exceed the smaller disc's diameter", p.width_factor);
      out.push_back({"width_factor", buf});
    }
    const admissible::Strip strip{p.sigma_t, p.sigma_c};
    auto rs = [&](double sn) { return p.envelope.shear(sn, p.sigma_t, p.sigma_c, p.tau); };
    const auto shear = admissible::worst_ratio(strip, rs, [&](double sn) { return strip.shear_capacity(sn); });
    if (shear.ratio > 1 + 1e-9) {
      std::snprintf(buf, sizeof buf,
                    "R_s exceeds the strip's Coulomb shear capacity (c = √(σ_c·σ_t)/2 = %s, tan φ = %.3g) by %.3g× at F_n/(B·t) = %s",
                    admissible::mpa(strip.cohesion()).c_str(), strip.tan_friction(), shear.ratio, admissible::mpa(shear.sigma_n).c_str());
      out.push_back({"shear_strength", buf});
    }
    if (p.plastic_rolling) {
      if (p.rolling_factor > 1) {
        std::snprintf(buf, sizeof buf, "rolling_factor %.3g exceeds 1: R_r = ρ_r·M_p above the strip's fully plastic moment", p.rolling_factor);
        out.push_back({"rolling_factor", buf});
      }
    } else {
      auto rr = [&](double sn) { return p.rolling_factor * rs(sn); };  // per B²·t
      const auto roll = admissible::worst_ratio(strip, rr, [&](double sn) { return strip.plastic_moment(sn); });
      if (roll.ratio > 1 + 1e-9) {
        std::snprintf(buf, sizeof buf,
                      "R_r = ρ_r·B·R_s exceeds the strip's fully plastic moment M_p by %.3g× at F_n/(B·t) = %s "
                      "(rolling_strength: plastic keeps R_r = ρ_r·M_p inside it)",
                      roll.ratio, admissible::mpa(roll.sigma_n).c_str());
        out.push_back({"rolling_factor", buf});
      }
    }
    if (p.rolling_residual > 3) {
      std::snprintf(buf, sizeof buf, "rolling_residual %.3g exceeds 3: ζ·F_n·B/6 above F_n·B/2, the resultant beyond the strip's edge", p.rolling_residual);
      out.push_back({"rolling_residual", buf});
    }
    admissible::check_friction(out, "friction", p.friction);
    return out;
  }

  static bool needs_rotation(const Params&) { return true; }
  static bool acts_apart(const State& s) { return int(s.status) == bonded; }
  static void separate(State& s) { s = State{0, 0, 0, 0, unbonded, 1}; }
  static double normal_stiffness(const Params& p, const ContactKinematics&) { return p.k.kn; }
  static double max_normal_stiffness(const Params& p, double, double) { return p.k.kn; }
  static double max_shear_stiffness(const Params& p, double, double) { return p.k.ks; }
  static double max_rotational_stiffness(const Params& p, double rbar) {
    const double b = p.width_factor * rbar;
    return p.k.kn * b * b / 12;
  }
  static double moment_of(const State& s) { return s.m; }
  static int status_of(const State& s) { return int(s.status); }

  static void make_bond(State& s, double overlap, double factor) { s = State{0, 0, 0, overlap, bonded, factor}; }

  // The step. Most bonded contacts, most steps, are far inside every strength: that test and the residual
  // contact are small enough for GCC to inline into the contact loop, kinematics and result in registers; the
  // rest (a strength evaluated, a break and its released energy) is `bonded_step`, out of line, and takes the
  // overlap rather than the kinematics, whose address would pin them to memory. Forcing the whole law inline
  // made the loop slower (bonded_10k, one thread: 0.0624 against 0.0575 µs per particle-step), this split
  // faster (0.0394 against 0.0578; scenarios/bench/README.md). The same arithmetic as one function: the same bytes.
  static ContactForce force(const ContactKinematics& k, State& s, const Params& p) {
    const double b = p.width_factor * k.mean_radius();
    const double km = p.k.kn * b * b / 12;
    const double fs = s.fs - p.k.ks * k.vs * k.dt;
    const double m = s.m - km * k.omega_rel * k.dt;
    if (int(s.status) == bonded) {
      const double fn = p.k.kn * (k.overlap - s.delta0);
      const double bt = b * p.thickness * s.factor;
      const double rt = p.sigma_t * bt, rc = p.sigma_c * bt;
      // Far enough inside the shear envelope that R_s need not be evaluated (shear_lower_bound is 0 outside
      // −R_t < F_n < R_c, so this also excludes tension and compression); R_r does not depend on R_s.
      if (!p.elliptic && p.plastic_rolling && std::abs(fs) < p.envelope.shear_lower_bound(fn, rt, rc, p.tau * bt) &&
          std::abs(m) < rolling_strength(p, fn, rt, rc, 0, b)) {
        s.fn = fn;
        s.fs = fs;
        s.m = m;
        return {fn, fs, m};
      }
      return bonded_step(k.overlap, s, p, b, km, fn, fs, m, rt, rc, bt);
    }
    return residual(k.overlap, s, p, b, fs, m);
  }

  // A bonded contact not far inside its strengths: R_s and R_r evaluated, and a break when one is reached.
  [[gnu::noinline]] static ContactForce bonded_step(double overlap, State& s, const Params& p, double b, double km,
                                                    double fn, double fs, double m, double rt, double rc, double bt) {
    BreakMode mode = BreakMode::none;
    if (fn <= -rt) {
      mode = BreakMode::tension;
    } else if (fn >= rc) {
      mode = BreakMode::compression;
    } else {
      const double rs = p.envelope.shear(fn, rt, rc, p.tau * bt), rr = rolling_strength(p, fn, rt, rc, rs, b);
      if (!p.elliptic) {
        if (std::abs(fs) >= rs) mode = BreakMode::shear;
        else if (std::abs(m) >= rr) mode = BreakMode::rolling;
      } else {
        const double a = rs > 0 ? (fs / rs) * (fs / rs) : 1e300, c = rr > 0 ? (m / rr) * (m / rr) : 1e300;
        if (a + c >= 1) mode = a >= 1 ? BreakMode::shear : (c >= 1 ? BreakMode::rolling : BreakMode::combined);
      }
    }
    if (mode == BreakMode::none) {
      s.fn = fn;
      s.fs = fs;
      s.m = m;
      return {fn, fs, m};
    }
    s.status = broken;
    ContactForce out = residual(overlap, s, p, b, fs, m);
    out.broke = mode;
    out.break_fn = fn;
    out.break_fs = fs;
    out.break_moment = m;
    auto energy = [&](double n, double t, double mm) { return 0.5 * n * n / p.k.kn + 0.5 * t * t / p.k.ks + 0.5 * mm * mm / km; };
    out.released = energy(fn, fs, m) - energy(out.fn, out.fs, out.moment);
    return out;
  }

  // Residual (broken) or never-bonded contact: no tension, friction and rolling caps.
  static ContactForce residual(double overlap, State& s, const Params& p, double b, double fs, double m) {
    const double fn = p.k.kn * std::max(0.0, overlap - s.delta0);
    const double cap_s = p.friction * fn, cap_m = p.rolling_residual * fn * b / 6;
    s.fn = fn;
    s.fs = std::clamp(fs, -cap_s, cap_s);
    s.m = std::clamp(m, -cap_m, cap_m);
    return {s.fn, s.fs, s.m};
  }

  // Strain energy (contact_laws/README.md): ½F_n²/kn + ½F_s²/ks + ½M²/k_m.
  static double strain_energy(const State& s, const ContactKinematics& k, const Params& p) {
    const double km = max_rotational_stiffness(p, k.mean_radius());
    return 0.5 * s.fn * s.fn / p.k.kn + 0.5 * s.fs * s.fs / p.k.ks + (km > 0 ? 0.5 * s.m * s.m / km : 0);
  }
};

}  // namespace rockdem
