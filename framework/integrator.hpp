#pragma once
// Explicit central differences (velocity Verlet with velocities half a step out of phase), with Cundall's
// local non-viscous damping F_d = −α·|F|·sign(v) per degree of freedom. Fixed degrees of freedom keep their
// imposed velocity.
#include <algorithm>
#include <cmath>
#include <vector>

#include <omp.h>

#include "framework/particles.hpp"

namespace rockdem {

struct MotionStats {
  double max_disp2 = 0;  // largest squared displacement since the neighbour list was built
  double max_step2 = 0;  // largest squared displacement in this step (instability check)
  long not_finite = 0;   // particles whose step is not a number or infinite (std::max would drop a NaN)
};

// Branch-free: velocity signs are random in a vibrating assembly, so a branch here mispredicts half the time.
inline double damped(double f, double v, double alpha) {
  return f - alpha * std::abs(f) * double((v > 0) - (v < 0));
}

// With `Clumped`, clump members are left to the clump pass (framework/clumps.hpp), which needs their places
// unchanged: it sums their forces' moments about the clump's centroid at the places they acted at.
// `ranges` (threads + 1 bounds, or nullptr for equal parts): the particles each thread integrates, the contact
// pass's (ContactModel::particle_ranges) so that each thread reads the forces its own core wrote.
template <bool Rotation, bool Clumped = false>
MotionStats integrate(Particles& p, double dt, double alpha, const Vec2* ref, int threads, const std::vector<size_t>* ranges = nullptr) {
  double max_disp2 = 0, max_step2 = 0;  // max is exact in any order: thread count does not matter
  long not_finite = 0;
  const long n = long(p.size());
  Vec2* pos = p.pos.data();
  Vec2* vel = p.vel.data();
  const Vec2* force = p.force.data();
  const double* inv_m = p.inv_mass.data();
  const uint8_t* fixed = p.fixed.data();
  double* omega = p.omega.data();
  double* angle = p.angle.data();
  const double* torque = p.torque.data();
  const double* inv_i = p.inv_inertia.data();
  const int32_t* clump = p.clump.data();
#pragma omp parallel num_threads(threads) reduction(max : max_disp2, max_step2) reduction(+ : not_finite) if (threads > 1)
  {
  const long parts = omp_get_num_threads(), part = omp_get_thread_num();
  const bool given = ranges && long(ranges->size()) == parts + 1 && long(ranges->back()) == n;
  const long lo = given ? long((*ranges)[size_t(part)]) : n * part / parts;
  const long hi = given ? long((*ranges)[size_t(part) + 1]) : n * (part + 1) / parts;
  for (long i = lo; i < hi; ++i) {
    if constexpr (Clumped)
      if (clump[i] >= 0) continue;
    Vec2 v = vel[i];
    const Vec2 f = force[i];
    if (fixed[i] == 0) {
      v.x() += damped(f.x(), v.x(), alpha) * inv_m[i] * dt;
      v.y() += damped(f.y(), v.y(), alpha) * inv_m[i] * dt;
    } else {
      if (!(fixed[i] & 1)) v.x() += damped(f.x(), v.x(), alpha) * inv_m[i] * dt;
      if (!(fixed[i] & 2)) v.y() += damped(f.y(), v.y(), alpha) * inv_m[i] * dt;
    }
    vel[i] = v;
    const Vec2 step = v * dt;
    pos[i] += step;
    const double step2 = step.squaredNorm();
    max_step2 = std::max(max_step2, step2);
    not_finite += !std::isfinite(step2);
    max_disp2 = std::max(max_disp2, (pos[i] - ref[i]).squaredNorm());
    if constexpr (Rotation) {  // in the same loop: one parallel region per step, not two
      if (!(fixed[i] & 4)) omega[i] += damped(torque[i], omega[i], alpha) * inv_i[i] * dt;
      angle[i] += omega[i] * dt;
    }
  }
  }
  return {max_disp2, max_step2, not_finite};
}

}  // namespace rockdem
