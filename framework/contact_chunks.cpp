#include "framework/contact_chunks.hpp"

#include <algorithm>

namespace rockdem {

void ContactChunks::prepare(const PairList& pairs, size_t particles, int threads) {
  if (threads_ != threads || owner_.size() != particles || pairs_ != pairs.size())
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
  assign_owners(pairs, owner_.size());
}

void ContactChunks::plan_equal_counts(const PairList& pairs, size_t particles, int threads) {
  threads_ = threads;
  pairs_ = pairs.size();
  start_.assign(size_t(threads) + 1, 0);
  for (int t = 0; t <= threads; ++t) start_[size_t(t)] = pairs.size() * size_t(t) / size_t(threads);
  slots_.resize(size_t(threads));
  events_.resize(size_t(threads));
  assign_owners(pairs, particles);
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
    assign_owners(pairs, particles);
  }
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  passes_ = 0;
}

void ContactChunks::assign_owners(const PairList& pairs, size_t particles) {
  seconds_.assign(size_t(threads_), 0.0);
  passes_ = 0;
  owner_.assign(particles, uint8_t(255));
  for (int t = threads_ - 1; t >= 0; --t)
    for (size_t c = start_[size_t(t)]; c < start_[size_t(t) + 1]; ++c) {
      owner_[pairs.first[c]] = uint8_t(t);
      owner_[pairs.second[c]] = uint8_t(t);
    }
  particle_bounds_.assign(size_t(threads_) + 1, particles);
  particle_bounds_.front() = 0;
  for (size_t t = 1; t < size_t(threads_); ++t)
    particle_bounds_[t] = std::max(particle_bounds_[t - 1], start_[t] < pairs.size() ? size_t(pairs.first[start_[t]]) : particles);
  shared_.assign(size_t(threads_), {});
  for (size_t t = 1; t < size_t(threads_); ++t)
    for (size_t c = start_[t]; c < start_[t + 1]; ++c)
      if (owner_[pairs.first[c]] != t || owner_[pairs.second[c]] != t) shared_[t].push_back(uint32_t(c));
  for (std::vector<uint32_t>& s : shared_) s.push_back(UINT32_MAX);
  ++owners_version_;
  zeroed_.assign(size_t(threads_), {});
  for (uint32_t i = 0; i < uint32_t(particles);) {
    const uint8_t t = owner_[i] == 255 ? 0 : owner_[i];
    uint32_t end = i + 1;
    while (end < particles && (owner_[end] == 255 ? 0 : owner_[end]) == t) ++end;
    zeroed_[t].push_back({i, end});
    i = end;
  }
}

}  // namespace rockdem
