#pragma once
// The particle store: one plain array per property, indexed by particle. Positions, velocities and forces are
// arrays of 2-vectors because every contact reads both components together.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/vec.hpp"

namespace rockdem {

enum FixedDof : uint8_t { fix_x = 1, fix_y = 2, fix_rotation = 4 };

struct Particles {
  std::vector<Vec2> pos, vel, force;
  std::vector<double> angle, omega, torque;
  std::vector<double> radius, mass, inertia, inv_mass, inv_inertia;
  std::vector<uint32_t> material;
  std::vector<uint64_t> groups;  // bit g set: member of named group g
  std::vector<uint8_t> fixed;    // FixedDof bits: that velocity is imposed, not integrated
  std::vector<int32_t> clump;    // the rigid clump the disc is a member of (framework/clumps.hpp), or -1
  std::vector<int32_t> grain;    // the Voronoi grain voronoi_grains put the disc in, or -1
  // Bytes a disc takes in these arrays (what the step loop streams per disc, at most).
  static constexpr size_t bytes_per_disc = 3 * sizeof(Vec2) + 8 * sizeof(double) + sizeof(uint32_t) + sizeof(uint64_t) + sizeof(uint8_t) + 2 * sizeof(int32_t);

  size_t size() const { return pos.size(); }

  void resize(size_t n) {
    pos.resize(n, Vec2::Zero());
    vel.resize(n, Vec2::Zero());
    force.resize(n, Vec2::Zero());
    for (auto* a : {&angle, &omega, &torque, &radius, &mass, &inertia, &inv_mass, &inv_inertia}) a->resize(n, 0.0);
    material.resize(n, 0);
    groups.resize(n, 0);
    fixed.resize(n, 0);
    clump.resize(n, -1);
    grain.resize(n, -1);
  }

  void add(const Vec2& p, double r) {
    size_t n = size();
    resize(n + 1);
    pos[n] = p;
    radius[n] = r;
  }

  // Reorders every array by `order` (new index k takes old index order[k]); a shorter `order` keeps only those.
  void permute(const std::vector<uint32_t>& order);
};

// FNV-1a over the bits of positions and radii, as 16 hex digits.
std::string state_hash(const Particles& p);

}  // namespace rockdem
