#pragma once
// The contact loop's second part: the geometry of a contact, from the two bodies' positions and velocities to
// the relative motion a law sees (ContactKinematics), for disc–disc and disc–wall pairs.
#include <cmath>
#include <cstdint>

#include "framework/contact_model.hpp"
#include "framework/particles.hpp"
#include "framework/walls.hpp"

namespace rockdem {

namespace detail {

// The contact passes call these once per candidate pair. GCC stopped inlining the pair geometry into the serial
// pass once the translation unit that instantiates every law grew (ce88194), and the call cost the granular step
// 38 % at one thread: the pieces below are forced inline. particle_pair_kinematics, used outside the step, is
// not.
#define ROCKDEM_HOT_INLINE [[gnu::always_inline]] inline

// The relative motion of the pair along n (for touching pairs, and for bonded pairs that act apart).
ROCKDEM_HOT_INLINE void particle_pair_motion(const Particles& p, uint32_t i, uint32_t j, double dt, const Vec2& n,
                                             ContactKinematics& k) {
  Vec2 s = perp(n);
  Vec2 dv = p.vel[j] - p.vel[i];
  k.vn = dv.dot(n);
  k.vs = dv.dot(s) - p.omega[i] * p.radius[i] - p.omega[j] * p.radius[j];
  k.omega_rel = p.omega[j] - p.omega[i];
  k.dt = dt;
  k.ri = p.radius[i];
  k.rj = p.radius[j];
  k.inv_mi = p.inv_mass[i];
  k.inv_mj = p.inv_mass[j];
}

// The centres' separation of the pair (i, j), before any square root: most candidate pairs of a granular
// scene do not touch, and a law that does not act apart needs nothing more of them.
struct PairSeparation {
  Vec2 d;        // from i to j
  double dist2;  // |d|²
  double rsum;   // r_i + r_j
  bool touching() const { return dist2 < rsum * rsum; }
};
ROCKDEM_HOT_INLINE PairSeparation particle_pair_separation(const Particles& p, uint32_t i, uint32_t j) {
  const Vec2 d = p.pos[j] - p.pos[i];
  return {d, d.squaredNorm(), p.radius[i] + p.radius[j]};
}

// The normal, the overlap (negative for a gap) and the relative motion, from the separation.
ROCKDEM_HOT_INLINE void particle_pair_motion(const Particles& p, uint32_t i, uint32_t j, double dt, const PairSeparation& sep,
                                             Vec2& n, ContactKinematics& k) {
  const double dist = std::sqrt(sep.dist2);
  n = dist > 0 ? Vec2(sep.d / dist) : Vec2(1, 0);
  k.overlap = sep.rsum - dist;
  particle_pair_motion(p, i, j, dt, n, k);
}

// Kinematics of the pair (i, j): returns false when the discs do not touch (n and the overlap are set either way,
// the motion only for touching pairs), for the stress and energy sums outside the step; both contact passes use
// the pieces above.
inline bool particle_pair_kinematics(const Particles& p, uint32_t i, uint32_t j, double dt, Vec2& n, ContactKinematics& k) {
  Vec2 d = p.pos[j] - p.pos[i];
  double dist2 = d.squaredNorm();
  double rsum = p.radius[i] + p.radius[j];
  if (dist2 >= rsum * rsum) {
    k.overlap = rsum - std::sqrt(dist2);
    n = dist2 > 0 ? Vec2(d / std::sqrt(dist2)) : Vec2(1, 0);
    return false;
  }
  double dist = std::sqrt(dist2);
  n = dist > 0 ? Vec2(d / dist) : Vec2(1, 0);
  k.overlap = rsum - dist;
  particle_pair_motion(p, i, j, dt, n, k);
  return true;
}

// Particle i against wall w: the wall is body j (no rotation, infinite mass), n points from particle to wall.
ROCKDEM_HOT_INLINE bool wall_pair_kinematics(const Particles& p, const Wall& w, uint32_t i, double dt, Vec2& n,
                                 ContactKinematics& k) {
  Vec2 q = closest_on_wall(w, p.pos[i]);
  Vec2 d = q - p.pos[i];
  double dist2 = d.squaredNorm();
  double r = p.radius[i];
  double dist = std::sqrt(dist2);
  n = dist > 0 ? Vec2(d / dist) : -w.inward;
  k.overlap = r - dist;
  Vec2 s = perp(n);
  Vec2 dv = w.velocity - p.vel[i];
  k.vn = dv.dot(n);
  k.vs = dv.dot(s) - p.omega[i] * r;
  k.omega_rel = -p.omega[i];
  k.dt = dt;
  k.ri = r;
  k.rj = 0;
  k.inv_mi = p.inv_mass[i];
  k.inv_mj = 0;
  return dist2 < r * r;
}

}  // namespace detail

}  // namespace rockdem
