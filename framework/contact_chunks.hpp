#pragma once
// The split of the particle–particle contacts between threads, for the threaded pass of the contact loop
// (ContactForces<Law>::forces_parallel). The contacts are cut into one contiguous chunk per thread. A
// particle is written directly only by the lowest chunk that touches it (its owner); a higher chunk leaves its
// share for that particle in a slot, and the slots are added afterwards in contact order. Every particle thus
// receives its contributions in ascending contact order, as in the serial pass: the sums are bit-identical
// whatever the thread count and wherever the chunks are cut. The owners also split the wall contacts (each
// thread those of its particles, after the slots are added) and the integration (contiguous ranges cut where
// the chunks begin), so that a thread mostly reads and writes what its own core's cache holds.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/contact_model.hpp"
#include "framework/neighbor.hpp"
#include "framework/vec.hpp"

namespace rockdem {

class ContactChunks {
 public:
  struct Slot {
    uint32_t particle;
    Vec2 force;
    double torque;
  };

  // Call before each threaded pass: plans the chunks when the contacts, the particles or the thread count
  // changed, and moves the bounds every `rebalance_steps` passes by the time each thread worked.
  void prepare(const PairList& pairs, size_t particles, int threads);
  // The contacts changed wholesale (a load): plan afresh at the next pass.
  void invalidate() { threads_ = 0; }
  // A neighbour-list rebuild: the pair keys where the chunks are cut now, and then the same cuts in the new
  // list, so that the balance measured before the rebuild carries over (rebuilds can come more often than
  // every rebalance_steps steps).
  std::vector<uint64_t> cut_keys(const PairList& pairs) const;
  void follow(const std::vector<uint64_t>& keys, const PairList& pairs);

  size_t begin(int t) const { return start_[size_t(t)]; }
  size_t end(int t) const { return start_[size_t(t) + 1]; }
  const uint8_t* owners() const { return owner_.data(); }
  // The particles whose forces thread t zeroes before its pass, as runs of consecutive indices: those its chunk
  // owns (no other thread writes them), for the first thread also those no chunk touches. Runs, not a list:
  // zeroed one by one through a list, they took 5 µs of a granular step's 170 at two threads (2026-12-24).
  struct Run {
    uint32_t begin, end;
  };
  const std::vector<Run>& zeroed(int t) const { return zeroed_[size_t(t)]; }
  std::vector<Slot>& slots(int t) { return slots_[size_t(t)]; }
  // Chunk t's contacts with a particle that a lower chunk owns, ascending, then UINT32_MAX: the only ones whose
  // forces the pass does not write directly.
  const std::vector<uint32_t>& shared(int t) const { return shared_[size_t(t)]; }
  std::vector<BondEvent>& events(int t) { return events_[size_t(t)]; }
  // The particles each thread integrates after the pass: contiguous ranges [bounds[t], bounds[t + 1]) cut
  // where chunk t's first particle begins (the pairs are sorted by their first particle), so that a thread
  // integrates the particles whose forces it wrote, not those of the other core's cache (on the granular bench
  // the thread integrating the upper half of an even split took 1.36 × the other, 2026-12-24).
  const std::vector<size_t>& particle_bounds() const { return particle_bounds_; }
  // Changes whenever the owners do (what a list kept per owner must follow).
  uint64_t owners_version() const { return owners_version_; }
  // The time chunk t's work took, added from inside the pass by the thread that ran it: the chunk, its wall
  // contacts and (chunk 0) the slots, the waits left out (one thread at a time per entry: no race).
  void add_seconds(int t, double s) { seconds_[size_t(t)] += s; }

  // Contacts do not cost the same (a bond under load, a residual contact, a pair within the skin that does not
  // touch), and where the costly ones lie changes as a specimen breaks: equal counts leave one thread waiting.
  static constexpr int rebalance_steps = 64;

 private:
  void plan_equal_counts(const PairList& pairs, size_t particles, int threads);
  void rebalance(const PairList& pairs, size_t particles);
  void assign_owners(const PairList& pairs, size_t particles);

  int threads_ = 0;
  size_t pairs_ = 0;
  int passes_ = 0;                 // passes since the bounds were last set
  std::vector<size_t> start_;      // chunk t is [start_[t], start_[t + 1])
  std::vector<uint8_t> owner_;     // per particle: the lowest chunk that touches it
  std::vector<size_t> particle_bounds_;
  uint64_t owners_version_ = 0;
  std::vector<std::vector<Run>> zeroed_;
  std::vector<double> seconds_;    // per chunk: time taken since the bounds were last set
  std::vector<std::vector<Slot>> slots_;
  std::vector<std::vector<uint32_t>> shared_;
  std::vector<std::vector<BondEvent>> events_;
};

}  // namespace rockdem
