#pragma once
// Rigid walls: straight segments, or circular arcs (the curved jaws of the ISRM Brazilian test), that translate
// with an imposed velocity and accumulate the force the particles exert on them. Controllers set the velocity;
// the integrator moves them.
#include <string>
#include <vector>

#include "framework/vec.hpp"

namespace rockdem {

struct Wall {
  std::string name;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();  // end points
  Vec2 inward = Vec2::Zero();               // unit normal pointing into the specimen (for stresses and servo)
  Vec2 velocity = Vec2::Zero();
  Vec2 force = Vec2::Zero();                // force exerted by the particles, this step
  double normal_stiffness = 0;              // Σ kn of touching contacts this step (servo gain)
  int contacts = 0;                         // touching contacts this step
  // 0: the straight segment a–b. Otherwise the circular arc of this radius (at least half the chord a–b) through
  // a and b whose centre lies on the inward side of the chord: a concave jaw, its hollow toward the specimen,
  // spanning at most a half circle. `inward` is then the chord's normal.
  double arc_radius = 0;
};

// The closest point of segment [a, b] to c.
inline Vec2 closest_on_segment(const Vec2& a, const Vec2& b, const Vec2& c) {
  Vec2 ab = b - a;
  double len2 = ab.squaredNorm();
  double t = len2 > 0 ? (c - a).dot(ab) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return a + t * ab;
}

// An arc wall's circle: its centre, and the cosine of the half angle the arc spans seen from it (the arc is
// every direction from the centre within that angle of −inward).
struct ArcCircle {
  Vec2 centre = Vec2::Zero();
  double cos_half = 1;
};
ArcCircle arc_circle(const Wall& w);

// The closest point of an arc wall to c: on the arc where the direction from the centre falls inside its span,
// else the nearer end point. Out of line: the contact loop's straight path must stay as small as it was.
Vec2 closest_on_arc(const Wall& w, const Vec2& c);

// The closest point of a wall to c.
inline Vec2 closest_on_wall(const Wall& w, const Vec2& c) {
  if (w.arc_radius == 0) [[likely]]
    return closest_on_segment(w.a, w.b, c);
  return closest_on_arc(w, c);
}

// The point of a wall's face where distances between walls are measured (a specimen's height between its
// platens): a straight wall's a (any point of its line would do), an arc's middle (where a jaw meets the pole).
Vec2 face_point(const Wall& w);

// The wall's bounding box (an arc's bulge included).
struct WallBounds {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
};
WallBounds wall_bounds(const Wall& w);

// The wall drawn as a polyline: a and b for a straight wall, `segments` + 1 points along an arc.
std::vector<Vec2> wall_polyline(const Wall& w, int segments);

// The four walls of a rectangular specimen, found by name; `valid` when all four exist.
struct BoundaryBox {
  int left = -1, right = -1, bottom = -1, top = -1;
  bool valid() const { return has_sides() && has_platens(); }
  bool has_sides() const { return left >= 0 && right >= 0; }
  bool has_platens() const { return bottom >= 0 && top >= 0; }
  static BoundaryBox find(const std::vector<Wall>& walls);
  double width(const std::vector<Wall>& w) const { return face_point(w[right]).x() - face_point(w[left]).x(); }
  double height(const std::vector<Wall>& w) const { return face_point(w[top]).y() - face_point(w[bottom]).y(); }
};

// A box of four walls around [x0,x1]×[y0,y1]. Each segment overhangs by `overhang` so the corners stay closed
// while the walls move toward each other.
std::vector<Wall> make_box(double x0, double x1, double y0, double y1, double overhang);

}  // namespace rockdem
