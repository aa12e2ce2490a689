#pragma once
// Rigid clumps: sets of member discs (they may overlap) that move as one body. The members stay particles of
// the particle store, so the contact loop, the neighbour list and every law see discs as before; a clump adds
// one translation and one rotation per body. Each step the members' forces and torques are summed into the
// clump (about its centroid), the clump is integrated with the same local damping as a disc, and the members
// are placed rigidly from it, their velocities those of the rigid body at their centres. Members of one clump
// never contact each other (the neighbour list leaves such pairs out). A disc in no clump is a body of its own.
//
// Mass and moment of inertia come from the area of the members' union (overlaps counted once), integrated
// along the union's boundary by Green's theorem: exact up to the quadrature of circular arcs, whose error
// is below 1e-13 relative (tested against the closed-form lens of two discs).
#include <cstdint>
#include <vector>

#include "framework/integrator.hpp"
#include "framework/particles.hpp"
#include "framework/vec.hpp"

namespace rockdem {

// Area, centroid and polar second moment of area about the centroid of a union of discs.
struct UnionProperties {
  double area = 0;
  Vec2 centroid = Vec2::Zero();
  double polar_moment = 0;  // ∫∫ |x − centroid|² dA
};
UnionProperties union_properties(const std::vector<Circle>& circles);

struct Clumps {
  // One entry per clump.
  std::vector<Vec2> pos, vel, force;          // centroid, its velocity, the force summed over the members
  std::vector<double> angle, omega, torque;   // rotation, its rate, the torque about the centroid
  std::vector<Vec2> rotation;                 // (cos θ, sin θ), kept by composition, not recomputed from θ
  std::vector<double> mass, inertia;
  std::vector<uint8_t> fixed;                 // FixedDof bits held by any member (set by controllers)
  std::vector<uint32_t> first;                // members of clump c: members[first[c] .. first[c + 1])
  // One entry per member, in clump order.
  std::vector<uint32_t> members;
  std::vector<Vec2> offset;          // the member's centre in the clump's frame (at angle 0)
  std::vector<double> angle_offset;  // the member's angle minus the clump's

  // Derived, for the step: 1/M, 1/I and the reach (the largest |offset| + radius of a member). add_clump,
  // remove_particles, load_state and Simulation::prepare keep them; whoever changes masses or offsets otherwise
  // calls refresh.
  std::vector<double> inv_mass, inv_inertia, reach;
  void refresh(const Particles& p);

  size_t size() const { return pos.size(); }
  bool empty() const { return pos.empty(); }
  size_t member_count(size_t c) const { return first[c + 1] - first[c]; }
  void clear() { *this = Clumps(); }
};

// Makes a clump of these particles at their present places. Its mass is density × thickness × the union's
// area; its velocity the members' mean, its spin zero. Throws ConfigError if a particle is already a member,
// or if the members do not form one body: each must reach another across a gap of at most `join_gap` (0:
// they overlap or touch; a rigid grain of discs cemented across gaps passes the largest gap it bridges).
uint32_t add_clump(Particles& p, Clumps& cl, const std::vector<uint32_t>& members, double density, double thickness,
                   double join_gap = 0);

// Keeps the particles `keep` names (in that order, as Particles::permute) and renumbers the clumps; a clump
// keeps all its members or none. Returns keep widened or narrowed to whole bodies: a clump loses all of its
// members when `keep` drops any of them.
std::vector<uint32_t> whole_bodies(const Particles& p, const Clumps& cl, const std::vector<uint32_t>& keep);
void remove_particles(Particles& p, Clumps& cl, const std::vector<uint32_t>& keep);

// The clump pass of a step, after the discs' integration (which leaves members alone: their inverse mass and
// inertia are zero). Members' displacements go into the same statistics as free discs'.
MotionStats integrate_clumps(Particles& p, Clumps& cl, double dt, double alpha, const Vec2* ref, int threads);

// Members placed and given velocities from their clumps' state (after a load, or after a clump was moved).
void place_members(Particles& p, const Clumps& cl);

// The area of clump c's members' union, where they are now.
double clump_area(const Particles& p, const Clumps& cl, size_t c);

// The centre a particle's contacts turn about: its clump's centroid, or its own centre.
inline Vec2 body_centre(const Particles& p, const Clumps& cl, uint32_t i) {
  return p.clump[i] < 0 ? p.pos[i] : cl.pos[size_t(p.clump[i])];
}

}  // namespace rockdem
