#pragma once
// Candidate pairs for contact detection: every particle pair and particle–wall pair closer than the skin,
// found on a cell grid and kept until some body has moved far enough that a new pair could have come into
// contact. Pairs are sorted (i < j, then by j) so contact state can be merged across rebuilds in one pass and
// forces are summed in an order that does not depend on when the list was rebuilt.
#include <cstdint>
#include <vector>

#include "framework/particles.hpp"
#include "framework/walls.hpp"

namespace rockdem {

struct PairList {
  std::vector<uint32_t> first, second;  // particle i < particle j, or wall index and particle index
  size_t size() const { return first.size(); }
  void clear() { first.clear(); second.clear(); }
};

class NeighborList {
 public:
  void build(const Particles& p, const std::vector<Wall>& walls, double skin);

  // A rebuild is due when two bodies may have closed a gap of `skin` since the last build.
  bool due(double max_particle_disp, double wall_disp, double skin) const;
  void note_radius_growth(double dr) { radius_growth_ += dr; }
  double wall_displacement(const std::vector<Wall>& walls) const;

  const PairList& particle_pairs() const { return pairs_; }
  const PairList& wall_pairs() const { return wall_pairs_; }
  const std::vector<Vec2>& reference_positions() const { return ref_pos_; }
  uint64_t builds() const { return builds_; }

 private:
  PairList pairs_, wall_pairs_;
  std::vector<Vec2> ref_pos_;
  std::vector<Vec2> wall_ref_a_, wall_ref_b_;
  std::vector<uint32_t> cell_start_, cell_items_;
  double radius_growth_ = 0;
  uint64_t builds_ = 0;
};

}  // namespace rockdem
