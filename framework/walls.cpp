#include "framework/walls.hpp"

#include <algorithm>
#include <cmath>

namespace rockdem {

ArcCircle arc_circle(const Wall& w) {
  const double r = w.arc_radius, half_chord2 = 0.25 * (w.b - w.a).squaredNorm();
  const double apothem = std::sqrt(std::max(0.0, r * r - half_chord2));  // centre to chord
  return {Vec2(0.5 * (w.a + w.b) + apothem * w.inward), apothem / r};
}

Vec2 closest_on_arc(const Wall& w, const Vec2& c) {
  const ArcCircle k = arc_circle(w);
  const Vec2 d = c - k.centre;
  const double dist = d.norm();
  if (dist == 0) return Vec2(k.centre - w.arc_radius * w.inward);  // every point of the arc is as near: its middle
  if (-d.dot(w.inward) >= k.cos_half * dist) return Vec2(k.centre + (w.arc_radius / dist) * d);
  return (c - w.a).squaredNorm() <= (c - w.b).squaredNorm() ? w.a : w.b;
}

Vec2 face_point(const Wall& w) {
  if (w.arc_radius == 0) return w.a;
  return Vec2(arc_circle(w).centre - w.arc_radius * w.inward);
}

WallBounds wall_bounds(const Wall& w) {
  WallBounds b{w.a.cwiseMin(w.b), w.a.cwiseMax(w.b)};
  if (w.arc_radius == 0) return b;
  // The arc reaches beyond its end points where it passes an axis direction (its middle, for a jaw facing along
  // an axis).
  const ArcCircle k = arc_circle(w);
  for (const Vec2& e : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)})
    if (-e.dot(w.inward) >= k.cos_half) {
      const Vec2 q = k.centre + w.arc_radius * e;
      b.lo = b.lo.cwiseMin(q), b.hi = b.hi.cwiseMax(q);
    }
  return b;
}

std::vector<Vec2> wall_polyline(const Wall& w, int segments) {
  if (w.arc_radius == 0) return {w.a, w.b};
  // Turned from a toward b about the centre, through the arc's middle (−inward), in equal angles.
  const ArcCircle k = arc_circle(w);
  const Vec2 from = w.a - k.centre, middle = -w.inward;
  const double sweep = 2 * std::acos(std::clamp(k.cos_half, -1.0, 1.0)) * (cross(from, middle) >= 0 ? 1 : -1);
  std::vector<Vec2> pts;
  for (int s = 0; s <= segments; ++s) {
    const double t = sweep * s / segments, c = std::cos(t), sn = std::sin(t);
    pts.push_back(s == 0 ? w.a : s == segments ? w.b : Vec2(k.centre + Vec2(c * from.x() - sn * from.y(), sn * from.x() + c * from.y())));
  }
  return pts;
}

BoundaryBox BoundaryBox::find(const std::vector<Wall>& walls) {
  BoundaryBox b;
  for (size_t i = 0; i < walls.size(); ++i) {
    const std::string& n = walls[i].name;
    if (n == "left") b.left = int(i);
    if (n == "right") b.right = int(i);
    if (n == "bottom") b.bottom = int(i);
    if (n == "top") b.top = int(i);
  }
  return b;
}

std::vector<Wall> make_box(double x0, double x1, double y0, double y1, double overhang) {
  std::vector<Wall> walls(4);
  walls[0].name = "left";
  walls[0].a = {x0, y0 - overhang};
  walls[0].b = {x0, y1 + overhang};
  walls[0].inward = {1, 0};
  walls[1].name = "right";
  walls[1].a = {x1, y0 - overhang};
  walls[1].b = {x1, y1 + overhang};
  walls[1].inward = {-1, 0};
  walls[2].name = "bottom";
  walls[2].a = {x0 - overhang, y0};
  walls[2].b = {x1 + overhang, y0};
  walls[2].inward = {0, 1};
  walls[3].name = "top";
  walls[3].a = {x0 - overhang, y1};
  walls[3].b = {x1 + overhang, y1};
  walls[3].inward = {0, -1};
  return walls;
}

}  // namespace rockdem
