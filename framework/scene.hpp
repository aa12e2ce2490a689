#pragma once
// Everything that is the state of a run: particles, walls, clock. Saved and loaded bit for bit.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/clumps.hpp"
#include "framework/flaw.hpp"
#include "framework/particles.hpp"
#include "framework/walls.hpp"

namespace rockdem {

struct Scene {
  Particles particles;
  Clumps clumps;  // rigid bodies of several particles; a particle in none is a body of its own
  std::vector<Wall> walls;
  BoundaryBox box;
  std::vector<std::string> group_names;  // bit g of Particles::groups is group_names[g]
  uint64_t groups_version = 0;           // bumped whenever group membership or the flaws change
  std::vector<Flaw> flaws;               // in the order the flaw modifiers cut them
  double thickness = 1.0;  // out-of-plane thickness t, m
  double time = 0;
  uint64_t step = 0;
  double dt = 0;
  double local_damping = 0;

  int wall_index(const std::string& name) const {
    for (size_t i = 0; i < walls.size(); ++i)
      if (walls[i].name == name) return int(i);
    return -1;
  }
};

}  // namespace rockdem
