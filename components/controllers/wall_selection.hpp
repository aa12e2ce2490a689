#pragma once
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

}  // namespace rockdem
