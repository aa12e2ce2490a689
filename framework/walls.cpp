#include "framework/walls.hpp"

namespace rockdem {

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
