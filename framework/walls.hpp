#pragma once
// Rigid walls: straight segments that translate with an imposed velocity and accumulate the force the
// particles exert on them. Controllers set the velocity; the integrator moves them.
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
};

// The four walls of a rectangular specimen, found by name; `valid` when all four exist.
struct BoundaryBox {
  int left = -1, right = -1, bottom = -1, top = -1;
  bool valid() const { return has_sides() && has_platens(); }
  bool has_sides() const { return left >= 0 && right >= 0; }
  bool has_platens() const { return bottom >= 0 && top >= 0; }
  static BoundaryBox find(const std::vector<Wall>& walls);
  double width(const std::vector<Wall>& w) const { return w[right].a.x() - w[left].a.x(); }
  double height(const std::vector<Wall>& w) const { return w[top].a.y() - w[bottom].a.y(); }
};

// A box of four walls around [x0,x1]×[y0,y1]. Each segment overhangs by `overhang` so the corners stay closed
// while the walls move toward each other.
std::vector<Wall> make_box(double x0, double x1, double y0, double y1, double overhang);

}  // namespace rockdem
