#pragma once
// Random numbers that are the same on every platform for a given seed: std::mt19937_64 is specified bit
// for bit by the standard, the distributions of the standard library are not, so we derive our own.
#include <cstdint>
#include <random>

namespace rockdem {

class Random {
 public:
  explicit Random(uint64_t seed) : gen_(seed) {}
  double uniform() { return double(gen_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace rockdem
