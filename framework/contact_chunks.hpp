#pragma once
// The split of the particle–particle contacts between threads, for the threaded pass of the contact loop
// (ContactForces<Law>::forces_parallel). The contacts are cut into one contiguous chunk per thread, and the
// particles into one contiguous range per thread, cut where each chunk's first particle begins (the pairs are
// sorted by their first particle, so chunk t touches no particle below range t). Each thread zeroes, sums and
// integrates its own range. A particle that a lower chunk also touches is deferred: every chunk leaves its
// share for it in a slot, and after the chunks its thread adds the slots chunk by chunk, each in contact order.
// Every particle thus receives its contributions in ascending contact order, as in the serial pass: the sums
// are bit-identical whatever the thread count and wherever the chunks are cut. No thread writes another's
// range during the chunks (the cores shared the lines of those particles, and their neighbours', at every
// step), and each thread then adds the wall contacts of its range.
#include <algorithm>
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
  // changed, and moves the bounds every `rebalance_steps` passes by the time each chunk took.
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
  // Per particle: the thread whose range holds it when it is deferred, otherwise 255 (its range's chunk writes
  // it directly).
  const uint8_t* deferred_to() const { return deferred_to_.data(); }
  // Chunk u's slots for the deferred particles of thread t's range, in contact order.
  std::vector<Slot>& slots(int u, int t) { return slots_[size_t(u) * size_t(threads_) + size_t(t)]; }
  // Chunk t's contacts with a deferred particle, ascending, then UINT32_MAX: the only ones whose forces the pass
  // does not write directly.
  const std::vector<uint32_t>& shared(int t) const { return shared_[size_t(t)]; }
  std::vector<BondEvent>& events(int t) { return events_[size_t(t)]; }
  // The threads' ranges [bounds[t], bounds[t + 1]), which they also integrate after the pass: a thread
  // integrating particles whose forces another core wrote ran slower (on the granular bench the upper half of
  // an even split took 1.36 × the other, 2026-12-24).
  const std::vector<size_t>& particle_bounds() const { return particle_bounds_; }
  // The range of thread t holding particle i.
  int range_of(uint32_t i) const {
    return int(std::upper_bound(particle_bounds_.begin() + 1, particle_bounds_.end() - 1, size_t(i)) - particle_bounds_.begin()) - 1;
  }
  // Changes whenever the ranges or the deferred particles do (what a list kept per range must follow).
  uint64_t ranges_version() const { return ranges_version_; }
  // Each thread adds the time its chunk took, from inside the pass (one slot per thread: no race).
  void add_seconds(int t, double s) { seconds_[size_t(t)] += s; }

  // Contacts do not cost the same (a bond under load, a residual contact, a pair within the skin that does not
  // touch), and where the costly ones lie changes as a specimen breaks: equal counts leave one thread waiting.
  static constexpr int rebalance_steps = 64;

 private:
  void plan_equal_counts(const PairList& pairs, size_t particles, int threads);
  void rebalance(const PairList& pairs, size_t particles);
  void assign_ranges(const PairList& pairs, size_t particles);

  int threads_ = 0;
  size_t pairs_ = 0;
  int passes_ = 0;                 // passes since the bounds were last set
  std::vector<size_t> start_;      // chunk t is [start_[t], start_[t + 1])
  std::vector<uint8_t> deferred_to_;
  std::vector<size_t> particle_bounds_;
  uint64_t ranges_version_ = 0;
  std::vector<double> seconds_;    // per chunk: time taken since the bounds were last set
  std::vector<std::vector<Slot>> slots_;  // threads × threads: [chunk][range]
  std::vector<std::vector<uint32_t>> shared_;
  std::vector<std::vector<BondEvent>> events_;
};

}  // namespace rockdem
