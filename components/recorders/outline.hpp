#pragma once
// The crack maps' outline and scale bar. The specimen's outline: the convex hull of the discs' rims (16 points on each), so that a
// rectangular specimen and a Brazilian disc are both drawn by their own edge.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <numbers>
#include <vector>

#include "framework/particles.hpp"

namespace rockdem {

inline std::vector<Vec2> specimen_outline(const Particles& p) {
  std::vector<Vec2> pts;
  pts.reserve(16 * p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i] == (fix_x | fix_y | fix_rotation)) continue;  // frozen far away (left the box), not the specimen
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * std::numbers::pi * k / 16;
      pts.push_back(p.pos[i] + p.radius[i] * Vec2(std::cos(a), std::sin(a)));
    }
  }
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  // Andrew's monotone chain: the lower hull left to right, then the upper hull back.
  std::vector<Vec2> hull(2 * pts.size());
  size_t n = 0;
  for (const Vec2& q : pts) {
    while (n >= 2 && cross(hull[n - 2], hull[n - 1], q) <= 0) --n;
    hull[n++] = q;
  }
  for (size_t k = pts.size() - 1, lower = n + 1; k-- > 0;) {
    while (n >= lower && cross(hull[n - 2], hull[n - 1], pts[k]) <= 0) --n;
    hull[n++] = pts[k];
  }
  hull.resize(n - 1);
  return hull;
}

// A scale bar's length: 1, 2 or 5 times a power of ten, at most a quarter of the specimen's width.
inline double scale_bar_length(double width) {
  const double quarter = 0.25 * width, decade = std::pow(10.0, std::floor(std::log10(quarter)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= quarter) return m * decade;
  return decade;
}

// Its label: "10 mm", "2 mm", "500 µm"...
inline std::string scale_bar_label(double length) {
  char buf[32];
  if (length >= 1) std::snprintf(buf, sizeof buf, "%g m", length);
  else if (length >= 1e-3) std::snprintf(buf, sizeof buf, "%g mm", length * 1e3);
  else std::snprintf(buf, sizeof buf, "%g \u00b5m", length * 1e6);
  return buf;
}

}  // namespace rockdem
