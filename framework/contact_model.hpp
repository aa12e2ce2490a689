#pragma once
// The contact loop's interface, first of its three parts: the records a law reads and returns (kinematics,
// force, break), the records the loop hands the rest of the engine (sums, events, saved state), and
// `ContactModel`, the one place where the law is type-erased. The geometry of a contact is in
// contact_geometry.hpp; the loop compiled for one law, ContactForces<Law>, in contact_loop.hpp, which only
// the file that registers the laws includes.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "framework/break_modes.hpp"
#include "framework/config.hpp"
#include "framework/neighbor.hpp"
#include "framework/random.hpp"
#include "framework/scene.hpp"

namespace rockdem {

// The relative motion of the two bodies at a contact over one step, in the contact frame.
// Frame: n is the unit normal from body i to body j, s = n rotated by +90°. The force on j is fn·n + fs·s and
// the force on i is its opposite; fn > 0 is compression. The moment acts on j (+moment) and on i (−moment).
// Because the stored shear force and moment are scalars in this frame, they rotate with the contact.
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

// What a law returns for one contact and one step.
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

// Sums over touching contacts, for measurements (computed only when something records or tests them).
struct ContactSums {
  size_t particle_contacts = 0, wall_contacts = 0;
  double sum_force = 0;             // Σ |f| over touching contacts
  double stress[2][2] = {{0, 0}, {0, 0}};  // Σ over particles Σ contacts (x_c − x_p) ⊗ f_c, compression positive
  double strain_energy = 0;
  double max_overlap_ratio = 0;  // the largest overlap over the smaller radius of its pair
};

// Raw per-contact state, for saving and loading (fields are the law's State members, in order).
struct ContactStateBlock {
  std::string law;
  std::vector<std::string> fields;
  std::vector<uint32_t> first, second;
  std::vector<double> values;  // size() × fields.size()
};

// A bond that broke: where, how, and under which loads. step and time are stamped by the simulation.
struct BondEvent {
  uint64_t step = 0;
  double time = 0;
  uint32_t i = 0, j = 0;
  Vec2 point = Vec2::Zero(), normal = Vec2::Zero();
  BreakMode mode = BreakMode::none;
  double fn = 0, fs = 0, moment = 0;
  double energy = 0;  // strain energy released by the break
};

// Which pairs a bond installer bonds: gap below `gap` (negative: overlap) or, with an interaction range γ > 1,
// centre distance at most γ·(r_i + r_j); both particles in `groups` (a bit mask; 0 = any) and, optionally, both
// centres inside a rectangle.
struct BondSelection {
  double gap = 0;
  double range = 1;
  // The stream of the law's `unbonded_fraction` draws, apart from the strength draws so that those of the
  // bonds that are made do not change with it.
  uint64_t unbonded_seed = 0;
  uint64_t groups = 0;
  bool region = false;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
};

struct BondCounts {
  size_t intact = 0, broken = 0;
};

// One particle–particle contact, by its index in the sorted pair list.
class ContactProbe {
 public:
  virtual ~ContactProbe() = default;
  virtual size_t pair_count() const = 0;
  virtual ContactForce pair_force(size_t c) const = 0;
  virtual int pair_status(size_t c) const = 0;
  virtual std::pair<uint32_t, uint32_t> pair_particles(size_t c) const = 0;
  virtual double pair_normal_stiffness(const Scene& scene, size_t c) const = 0;
  // Which parameters contact c uses: 0 the law's, k the k-th group_contact_law block's.
  virtual int pair_parameter_set(const Scene& scene, size_t c) const = 0;
};

class ContactModel {
 public:
  virtual ~ContactModel() = default;
  virtual std::string law_name() const = 0;
  virtual bool needs_rotation() const = 0;
  // Merge stored state into the new candidate lists (state of pairs that stay is kept).
  virtual void sync(const NeighborList& nl) = 0;
  // Sets every particle's force and torque to the sum over its contacts, and every wall's force. threads > 1
  // splits the particle–particle and the wall contacts; the result is bit-identical whatever the count.
  virtual void compute(Scene& scene, int threads) = 0;
  // After a threaded compute with `threads` threads: the particle ranges [r[t], r[t + 1]) whose forces thread t
  // wrote, for the integration to split the same way; nullptr after a serial one.
  virtual const std::vector<size_t>* particle_ranges(int threads) const = 0;
  // `disc_sums`, when given, also receives each disc's share of `stress`: four values per disc (xx, xy, yx,
  // yy), the sum over that disc's own contacts, walls included (the per-disc stress of the xdmf recorder).
  virtual ContactSums sums(const Scene& scene, std::vector<double>* disc_sums = nullptr) const = 0;
  // Largest stable step f·min √(m/Σk) over bodies, from the current candidate pairs.
  virtual double critical_timestep(const Scene& scene) const = 0;
  virtual ContactStateBlock save(bool walls) const = 0;
  virtual void load(const ContactStateBlock& block, bool walls) = 0;

  // Bonds, for the laws that have them.
  virtual bool has_bonds() const = 0;
  virtual size_t install_bonds(const Scene& scene, const BondSelection& sel, Random& rng) = 0;
  virtual BondCounts bond_counts() const = 0;
  // Breaks since the last call, in contact order (the simulation stamps and collects them).
  std::vector<BondEvent>& pending_events() { return events_; }
  // Candidate particle pairs evaluated so far, summed over steps (for cost per contact-step).
  uint64_t pair_steps() const { return pair_steps_; }
  // Bytes of one particle–particle contact record: its pair and its law state (what the loop streams).
  virtual size_t bytes_per_contact() const = 0;

  // The bounds the particle and group parameter sets break, when the scenario ran them with `admissible: false`.
  const std::vector<Violation>& inadmissible() const { return inadmissible_; }
  void set_inadmissible(std::vector<Violation> v) { inadmissible_ = std::move(v); }

  // Parameters for the contacts with the named walls only (the law's parameter block, validated).
  virtual void set_wall_params(const std::vector<std::string>& walls, const Params& block, double thickness) = 0;
  // Parameters for particle–particle contacts whose two particles are both in one of the groups of `mask`.
  virtual void set_group_params(uint64_t mask, const Params& block, double thickness) = 0;
  // Contacts between two discs of one Voronoi grain (by grain id, Particles::grain).
  virtual void set_grain_params(const Params& block, double thickness) = 0;
  // Parameters for the particle–particle contacts that lie across one of the named closed flaws.
  virtual void set_flaw_params(const std::vector<std::string>& flaws, const Params& block, double thickness) = 0;

  // Read access to single contacts, for tests and the two-particle contact test (not for the step loop).
  virtual const ContactProbe& probe() const = 0;

 protected:
  std::vector<BondEvent> events_;
  std::vector<Violation> inadmissible_;
  uint64_t pair_steps_ = 0;
};

}  // namespace rockdem
