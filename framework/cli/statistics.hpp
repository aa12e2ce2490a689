#pragma once
// Over-seed statistics of the commands that run a scenario several times (tradeoff, sweep).
#include <cmath>
#include <vector>

namespace rockdem {

inline double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::nan("") : s / double(v.size());
}

// The sample standard deviation (n − 1); 0 for fewer than two values, where there is no spread to estimate.
inline double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size() - 1));
}

}  // namespace rockdem
