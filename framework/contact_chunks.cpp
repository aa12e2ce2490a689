#include "framework/contact_chunks.hpp"

#include <algorithm>

namespace rockdem {

void ContactChunks::prepare(const PairList& pairs, size_t particles, int threads) {
  if (threads_ != threads || deferred_to_.size() != particles || pairs_ != pairs.size())
    plan_equal_counts(pairs, particles, threads);
  else if (passes_ >= rebalance_steps)
    rebalance(pairs, particles);
  ++passes_;
}

namespace {
uint64_t key(const PairList& l, size_t k) { return (uint64_t(l.first[k]) << 32) | l.second[k]; }
}  // namespace

std::vector<uint64_t> ContactChunks::cut_keys(const PairList& pairs) const {
  std::vector<uint64_t> keys;
  if (threads_ == 0 || pairs_ != pairs.size()) return keys;
  for (int t = 1; t < threads_; ++t) keys.push_back(begin(t) < pairs.size() ? key(pairs, begin(t)) : ~uint64_t(0));
  return keys;
}

void ContactChunks::follow(const std::vector<uint64_t>& keys, const PairList& pairs) {
  if (keys.empty() || size_t(threads_) != keys.size() + 1) return invalidate();
  start_.front() = 0;
  start_.back() = pairs.size();
  for (size_t t = 1; t < size_t(threads_); ++t) {
    size_t lo = start_[t - 1], hi = pairs.size();  // the first pair at or after the key: the lists are sorted
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (key(pairs, mid) < keys[t - 1]) lo = mid + 1;
      else hi = mid;
    }
    start_[t] = lo;
  }
  pairs_ = pairs.size();
  assign_ranges(pairs, deferred_to_.size());
}

void ContactChunks::plan_equal_counts(const PairList& pairs, size_t particles, int threads) {
  threads_ = threads;
  pairs_ = pairs.size();
  start_.assign(size_t(threads) + 1, 0);
  for (int t = 0; t <= threads; ++t) start_[size_t(t)] = pairs.size() * size_t(t) / size_t(threads);
  slots_.assign(size_t(threads) * size_t(threads), {});
  events_.resize(size_t(threads));
  assign_ranges(pairs, particles);
}

// Each chunk gets an equal share of the time measured, taking the cost per contact as uniform within each old
// chunk. A spread under 3 % is left alone (moving the bounds costs a pass over the contacts).
void ContactChunks::rebalance(const PairList& pairs, size_t particles) {
  const size_t threads = size_t(threads_);
  double total = 0, slowest = 0, fastest = 1e300;
  for (double s : seconds_) {
    total += s;
    slowest = std::max(slowest, s);
    fastest = std::min(fastest, s);
  }
  if (total > 0 && slowest > 1.03 * fastest) {
    std::vector<size_t> bounds(threads + 1, 0);
    bounds[threads] = pairs.size();
    size_t old = 0;      // the old chunk the next bound falls in
    double before = 0;   // the time of the old chunks before it
    for (size_t t = 1; t < threads; ++t) {
      const double target = total * double(t) / double(threads);
      while (old + 1 < threads && before + seconds_[old] < target) before += seconds_[old++];
      const size_t lo = start_[old], hi = start_[old + 1];
      const double share = seconds_[old] > 0 ? std::clamp((target - before) / seconds_[old], 0.0, 1.0) : 0.5;
      bounds[t] = std::max(bounds[t - 1], lo + size_t(share * double(hi - lo)));
    }
    start_ = std::move(bounds);
    assign_ranges(pairs, particles);
  }
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  passes_ = 0;
}

void ContactChunks::assign_ranges(const PairList& pairs, size_t particles) {
  seconds_.assign(size_t(threads_), 0.0);
  passes_ = 0;
  particle_bounds_.assign(size_t(threads_) + 1, particles);
  particle_bounds_.front() = 0;
  for (size_t t = 1; t < size_t(threads_); ++t)
    particle_bounds_[t] = std::max(particle_bounds_[t - 1], start_[t] < pairs.size() ? size_t(pairs.first[start_[t]]) : particles);
  // A particle is deferred when a chunk below its range touches it (no chunk above its range can).
  deferred_to_.assign(particles, uint8_t(255));
  for (size_t u = 0; u + 1 < size_t(threads_); ++u)
    for (size_t c = start_[u]; c < start_[u + 1]; ++c)
      for (const uint32_t k : {pairs.first[c], pairs.second[c]})  // the first too: a cut can split its pairs
        if (k >= particle_bounds_[u + 1]) deferred_to_[k] = uint8_t(range_of(k));
  shared_.assign(size_t(threads_), {});
  for (size_t t = 0; t < size_t(threads_); ++t) {
    for (size_t c = start_[t]; c < start_[t + 1]; ++c)
      if (deferred_to_[pairs.first[c]] != 255 || deferred_to_[pairs.second[c]] != 255) shared_[t].push_back(uint32_t(c));
    shared_[t].push_back(UINT32_MAX);
  }
  ++ranges_version_;
}

}  // namespace rockdem
