#pragma once
// How closely a disc of discs fills its circle at the rim: the discs that stick out farthest in some direction
// from the centre (the rim discs: those a jaw or platen coming in along that direction meets first) and how far
// inside the circle they lie. A rim carved from a square packing lies up to a disc's radius inside it; one
// packed against the circle touches it everywhere.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "framework/vec.hpp"

namespace rockdem::analysis {

struct RimProfile {
  std::vector<size_t> rim;   // the rim discs, by index, ascending
  double deepest_gap = 0;    // the largest radius − (|x − centre| + r) over them
  double deepest_dip = 0;    // the largest radius − h(θ) over the directions: h the support (outermost rim) along θ
};

// Sampled at `directions` equal angles (a few per rim disc resolves every rim disc's share of the rim).
inline RimProfile rim_profile(const std::vector<Vec2>& pos, const std::vector<double>& radius, const Vec2& centre, double circle,
                              int directions = 3600) {
  RimProfile out;
  for (int k = 0; k < directions && !pos.empty(); ++k) {
    const double t = 2 * std::numbers::pi * k / directions;
    const Vec2 u(std::cos(t), std::sin(t));
    size_t best = 0;
    double support = -1e300;
    for (size_t i = 0; i < pos.size(); ++i) {
      const double h = (pos[i] - centre).dot(u) + radius[i];
      if (h > support) support = h, best = i;
    }
    out.deepest_dip = std::max(out.deepest_dip, circle - support);
    if (out.rim.empty() || out.rim.back() != best) out.rim.push_back(best);
  }
  std::sort(out.rim.begin(), out.rim.end());
  out.rim.erase(std::unique(out.rim.begin(), out.rim.end()), out.rim.end());
  for (size_t i : out.rim) out.deepest_gap = std::max(out.deepest_gap, circle - (pos[i] - centre).norm() - radius[i]);
  return out;
}

}  // namespace rockdem::analysis
