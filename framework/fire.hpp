#pragma once
// FIRE, the fast inertial relaxation engine (Bitzek, Koskinen, Gähler, Moseler & Gumbsch 2006, Phys. Rev. Lett.
// 97:170201, with its parameters; FIRE 2.0's α₀ = 0.25 and N_delay = 20, Guénolé et al. 2020, Comput. Mater. Sci.
// 175:109584, settled the 3,308-disc specimen's installation more slowly, 2026-12-18), for the phases
// that only need a static state: packing, installation stress, floaters, confinement. Damped dynamics (Cundall's
// local damping) slows every mode by the same factor, so the long waves of a large specimen take a time that
// grows with its size squared; FIRE keeps the inertia of a downhill motion, turns the velocity toward the force,
// and stops every body the moment the system goes uphill (power P = F·v ≤ 0).
//
// How it sits in the explicit step: the step integrates as usual (no local damping), then FIRE looks at the
// forces of that step and the velocities just integrated: P = Σ F·v + Σ T·ω over every free degree of freedom of
// every body (free discs and clumps; a clump's force and torque are its members' sums). P > 0: v ← (1 − α)·v +
// α·|v|·F/|F| (and the same for ω with T, apart: they have different units); after N_delay steps downhill α
// shrinks by f_α and the time step grows by f_inc. P ≤ 0: every body stops, α returns to α₀ and the time step
// shrinks by f_dec. The step never exceeds the phase's (safety × the critical step): an explicit DEM step above
// it is unstable. The shrinking matters: at the phase's step a DEM assembly's fastest modes take only a few
// steps per period, and they alone would turn the power's sign every other step (a compressed chain of 200 discs
// went uphill in one step of three and never settled at the fixed step).
//
// Servo walls are not bodies with inertia here: a servo moves its wall at a rate proportional to the stress
// error, a first-order relaxation with no momentum to keep or lose, so FIRE leaves the walls to their servos.
//
// The sums are taken in blocks of a fixed size, each block in order, the blocks added in order: the same bytes at
// any thread count.
#include <cstdint>
#include <vector>

#include "framework/clumps.hpp"
#include "framework/particles.hpp"

namespace rockdem {

struct FireSettings {
  int delay = 5;               // N_delay: steps downhill before α shrinks and the step grows
  double alpha_start = 0.1;    // α₀: the share of the velocity turned toward the force
  double alpha_shrink = 0.99;  // f_α
  double dt_grow = 1.1;        // f_inc
  double dt_shrink = 0.5;      // f_dec
  double dt_min = 0.02;        // the smallest step, as a share of the phase's
};

class Fire {
 public:
  // dt_max: the phase's time step, which FIRE never exceeds.
  explicit Fire(double dt_max, FireSettings s = {}) : s_(s), alpha_(s.alpha_start), dt_max_(dt_max) {}
  // After a step's integration: turns or stops the velocities and sets the next step's dt. Returns true when the
  // system went uphill and every body was stopped.
  bool adjust(Particles& p, Clumps& cl, double& dt, int threads);
  uint64_t uphill_steps() const { return uphill_; }
  // What a checkpoint keeps, so that a resumed phase continues exactly.
  std::vector<double> state() const { return {alpha_, double(since_uphill_), double(uphill_), double(downhill_), dt_max_}; }
  void resume(const std::vector<double>& s) {
    if (s.size() != 5) return;
    alpha_ = s[0], since_uphill_ = int(s[1]), uphill_ = uint64_t(s[2]), downhill_ = uint64_t(s[3]), dt_max_ = s[4];
  }
  uint64_t downhill_steps() const { return downhill_; }
  double max_dt() const { return dt_max_; }

 private:
  FireSettings s_;
  double alpha_;
  double dt_max_;
  int since_uphill_ = 0;
  uint64_t uphill_ = 0, downhill_ = 0;
};

}  // namespace rockdem
