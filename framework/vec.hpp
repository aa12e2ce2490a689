#pragma once
#include <Eigen/Core>

namespace rockdem {

using Vec2 = Eigen::Vector2d;

// 2D cross product (z component): a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// Rotation by +90°: the contact tangent s from the normal n.
inline Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }

struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
};

}  // namespace rockdem
