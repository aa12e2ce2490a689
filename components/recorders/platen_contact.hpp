#pragma once
// How a Brazilian disc is loaded: the contacts each platen (or jaw) carries, the arc of the disc they spread
// over (the angle their contact points subtend at the disc's centre) and how far off the loading axis they
// bear (the angle of their mean direction from it). On a continuum the ISRM's curved jaws spread the load over
// about 10–15° of the disc at failure; a disc of discs bears where its rim sticks out.
#include <algorithm>
#include <cmath>

#include "framework/scene.hpp"

namespace rockdem {

// Means over the platens that touch the disc (both, unless it has come off one), counted from the positions.
struct PlatenContact {
  double contacts = 0;
  double arc = 0;     // [rad]
  double offset = 0;  // [rad]
};

inline PlatenContact platen_contact(const Scene& s, const Vec2& centre) {
  PlatenContact out;
  if (!s.box.has_platens()) return out;
  int touching = 0;
  const Particles& p = s.particles;
  for (int w : {s.box.top, s.box.bottom}) {
    const Wall& wall = s.walls[w];
    double lo = 1e300, hi = -1e300;
    Vec2 sum = Vec2::Zero();
    int count = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2 q = closest_on_wall(wall, p.pos[i]);
      if ((q - p.pos[i]).squaredNorm() >= p.radius[i] * p.radius[i]) continue;
      const Vec2 d = q - centre;  // the angle from the loading axis, which runs along −inward
      const double angle = std::atan2(d.dot(perp(wall.inward)), -d.dot(wall.inward));
      lo = std::min(lo, angle), hi = std::max(hi, angle);
      sum += d.normalized();
      ++count;
    }
    if (count == 0) continue;
    ++touching;
    out.contacts += count;
    out.arc += hi - lo;
    out.offset += std::acos(std::clamp(-sum.normalized().dot(wall.inward), -1.0, 1.0));
  }
  if (touching > 0) out.contacts /= touching, out.arc /= touching, out.offset /= touching;
  return out;
}

}  // namespace rockdem
