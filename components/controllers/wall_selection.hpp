#pragma once
// What a controller acts on, resolved when its phase begins: walls by name, discs by group.
#include <cstdint>
#include <string>
#include <vector>

#include "framework/config.hpp"
#include "framework/errors.hpp"
#include "framework/scene.hpp"

namespace rockdem {

// Wall names are resolved when the phase begins (walls exist only once the specimen is built).
inline std::vector<int> resolve_walls(const Scene& scene, const std::vector<std::string>& names, const std::string& who) {
  std::vector<int> out;
  for (const auto& n : names) {
    int w = scene.wall_index(n);
    if (w < 0) {
      std::string known;
      for (const auto& wall : scene.walls) known += (known.empty() ? "" : ", ") + wall.name;
      throw ConfigError(who + ": no wall named '" + n + "' in the specimen (walls: " + (known.empty() ? "none" : known) + ")");
    }
    out.push_back(w);
  }
  return out;
}

// The discs of a named group, resolved when the phase begins, like the walls; a group with none is an error.
inline std::vector<uint32_t> group_members(const Scene& scene, uint64_t bit, const std::string& group, const std::string& who) {
  std::vector<uint32_t> out;
  const Particles& p = scene.particles;
  for (uint32_t i = 0; i < p.size(); ++i)
    if (p.groups[i] & bit) out.push_back(i);
  if (out.empty()) throw ConfigError(who + ": group '" + group + "' holds no particles");
  return out;
}

}  // namespace rockdem
