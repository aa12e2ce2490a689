#pragma once
// What every contact law sees and returns. A law is pure physics: it gets the relative motion of the two
// bodies at the contact over one step and its own per-contact state, and returns the contact force and
// moment in the contact frame. It never sees particle arrays, so the same law serves particle–particle and
// particle–wall contacts, and the contact loop around it is compiled once per law (no virtual call inside).
//
// Frame: n is the unit normal from body i to body j, s = n rotated by +90°. The force on j is fn·n + fs·s and
// the force on i is its opposite; fn > 0 is compression. The moment acts on j (+moment) and on i (−moment).
// Because the stored shear force and moment are scalars in this frame, they rotate with the contact.
#include <cstdint>

namespace rockdem {

struct ContactKinematics {
  double overlap;     // δ = r_i + r_j − d (> 0 when the discs overlap); for a wall, r_i − distance
  double vn;          // relative normal velocity of j with respect to i at the contact, opening positive
  double vs;          // relative tangential velocity at the contact point, along s
  double omega_rel;   // ω_j − ω_i
  double dt;
  double ri, rj;      // rj = 0 for a wall
  double inv_mi, inv_mj;  // inv_mj = 0 for a wall

  double mean_radius() const { return rj > 0 ? 2 * ri * rj / (ri + rj) : ri; }
  double effective_mass() const { return 1.0 / (inv_mi + inv_mj); }
};

// How a bond failed; recorded in events.csv and run.h5.
enum class BreakMode : uint8_t { none = 0, tension, shear, rolling, compression, combined };
inline const char* break_mode_name(BreakMode m) {
  switch (m) {
    case BreakMode::tension: return "tension";
    case BreakMode::shear: return "shear";
    case BreakMode::rolling: return "rolling";
    case BreakMode::compression: return "compression";
    case BreakMode::combined: return "combined";
    default: return "none";
  }
}

struct ContactForce {
  double fn = 0;      // normal force, compression positive
  double fs = 0;      // shear force along s, acting on j
  double moment = 0;  // contact moment acting on j
  BreakMode broke = BreakMode::none;  // set on the step a bond breaks
  double break_fn = 0, break_fs = 0, break_moment = 0;  // the loads that broke it
  double released = 0;  // strain energy the break set free (the bond's share before minus after)
};

// Bond status kept in a law's state (as a double, so that the state stays plain doubles).
enum BondStatus : int { unbonded = 0, bonded = 1, broken = 2 };

}  // namespace rockdem
