#pragma once
// Rolling resistance for the unbonded linear contact, chosen by name (`rolling:`), compiled into the contact
// loop as a policy: `none` carries no moment and stores none.
#include <algorithm>

#include "contact_laws/law.hpp"
#include "framework/config.hpp"

namespace rockdem {

struct RollingParams {
  double width_factor = 1;  // jiang2005: B = β_r · r̄
  double friction = 0;      // rrlinear: μ_r
};

struct NoRolling {
  static constexpr bool has_moment = false;
  static constexpr const char* suffix = "";
};

// Jiang, Yu & Harris (2005): normal springs spread over a width B = β_r·r̄, so k_m = kn·B²/12, and the moment
// is capped when one edge of the strip unloads: |M| ≤ F_n·B/6.
struct Jiang2005Rolling {
  static constexpr bool has_moment = true;
  static constexpr const char* suffix = "+jiang2005";
  static double moment(double m, const ContactKinematics& k, double fn, double kn, double, const RollingParams& r) {
    const double b = r.width_factor * k.mean_radius();
    const double cap = fn * b / 6;
    return std::clamp(m - kn * b * b / 12 * k.omega_rel * k.dt, -cap, cap);
  }
  static double rotational_stiffness(double kn, double, double rbar, const RollingParams& r) {
    const double b = r.width_factor * rbar;
    return kn * b * b / 12;
  }
  static double stiffness(double kn, double ks, const ContactKinematics& k, const RollingParams& r) {
    return rotational_stiffness(kn, ks, k.mean_radius(), r);
  }
};

// PFC's rrlinear: k_r = ks·R², R = r_i·r_j/(r_i + r_j), |M| ≤ μ_r·R·F_n.
struct RRLinearRolling {
  static constexpr bool has_moment = true;
  static constexpr const char* suffix = "+rrlinear";
  static double moment(double m, const ContactKinematics& k, double fn, double, double ks, const RollingParams& r) {
    const double rr = k.rj > 0 ? k.ri * k.rj / (k.ri + k.rj) : k.ri;
    const double cap = r.friction * rr * fn;
    return std::clamp(m - ks * rr * rr * k.omega_rel * k.dt, -cap, cap);
  }
  static double rotational_stiffness(double, double ks, double rbar, const RollingParams&) {
    return ks * rbar * rbar;  // an upper bound (R ≤ r̄), for the time step
  }
  static double stiffness(double, double ks, const ContactKinematics& k, const RollingParams&) {
    const double rr = k.rj > 0 ? k.ri * k.rj / (k.ri + k.rj) : k.ri;
    return ks * rr * rr;
  }
};

}  // namespace rockdem
