#pragma once
// Orders particles along a Morton (Z-order) curve so that neighbours in space are neighbours in memory:
// the contact loop then reads particle data mostly from cache. Used by packers, before contacts exist.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "framework/particles.hpp"

namespace rockdem {

inline uint64_t morton_spread(uint32_t v) {
  uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

inline void spatial_sort(Particles& p) {
  const size_t n = p.size();
  if (n < 2) return;
  Vec2 lo = p.pos[0], hi = p.pos[0];
  for (const auto& x : p.pos) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double cell = *std::min_element(p.radius.begin(), p.radius.end());
  std::vector<uint64_t> key(n);
  for (size_t i = 0; i < n; ++i) {
    auto cx = uint32_t((p.pos[i].x() - lo.x()) / cell), cy = uint32_t((p.pos[i].y() - lo.y()) / cell);
    key[i] = morton_spread(cx) | (morton_spread(cy) << 1);
  }
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  p.permute(order);
}

}  // namespace rockdem
