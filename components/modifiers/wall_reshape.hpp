#pragma once
// What the modifiers that reshape a specimen's walls around it (`jaws`, `platens`) share: finding a named wall,
// giving it new ends with its sides kept, and starting the wall contacts afresh afterwards.
#include <string>

#include "framework/config.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

// The wall named `name`, with the direction it faces the specimen; a refusal names the block's `walls` key.
inline Wall& wall_to_reshape(Scene& scene, const std::string& name, const ConfigNode& block, const std::string& who) {
  const int index = scene.wall_index(name);
  if (index < 0) block.child("walls").fail(who + ": no wall named '" + name + "' in the specimen");
  Wall& w = scene.walls[size_t(index)];
  if (w.inward.norm() == 0) block.child("walls").fail(who + ": wall '" + name + "' has no inward direction");
  return w;
}

// New ends `first` → `last` (ascending along `across`), in the order the wall had them so that a and b keep their
// sides; `arc_radius` 0 for a straight wall. The force and contact count of the old face are dropped.
inline void reshape_wall(Wall& w, const Vec2& first, const Vec2& last, const Vec2& across, const Vec2& inward, double arc_radius) {
  const bool forward = (w.b - w.a).dot(across) >= 0;
  w.a = forward ? first : last;
  w.b = forward ? last : first;
  w.inward = inward;
  w.arc_radius = arc_radius;
  w.force.setZero();
  w.contacts = 0;
}

// Wall contacts are indexed by wall and carry their shear history against the old face: they start afresh.
inline void restart_wall_contacts(Simulation& sim) {
  sim.contacts->load(ContactStateBlock{}, true);
  sim.invalidate_neighbors();
}

}  // namespace rockdem
