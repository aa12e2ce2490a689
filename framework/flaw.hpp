#pragma once
// A pre-existing flaw: a straight slot of given length and aperture, centred at `centre`, inclined `angle`
// from +x. Open flaws are cut out of the specimen (their discs removed); closed ones keep their discs. No contact
// across a flaw's line is bonded, and those across a closed one take the flaw's own contact parameters. Part of the scene, so
// the bond installer, the contact law's parameter sets and the crack analysis read the same geometry.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "framework/vec.hpp"

namespace rockdem {

struct Flaw {
  std::string name;
  Vec2 centre = Vec2::Zero();
  double length = 0, aperture = 0, angle = 0;  // m, m, rad
  bool closed = false;

  Vec2 direction() const { return Vec2(std::cos(angle), std::sin(angle)); }
  // k = 0: the end at −direction, k = 1: the end at +direction.
  Vec2 tip(int k) const { return centre + (k == 0 ? -0.5 : 0.5) * length * direction(); }
  double distance_to_line(const Vec2& x) const {
    const Vec2 a = tip(0), ab = tip(1) - a;
    const double t = std::clamp((x - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    return (x - (a + t * ab)).norm();
  }
  // Distance from x to the circle of the slot's round end at tip k (0 inside that circle): a crack from the tip
  // leaves that outline, aperture/2 beyond the tip point on the centre line.
  double distance_to_tip(int k, const Vec2& x) const { return std::max(0.0, (x - tip(k)).norm() - 0.5 * aperture); }
  // Whether x is in the zone of tip k: within `radius` of the round end, and no more than `radius` back along the
  // slot from the tip point. Measured from the round end, the zone holds the first breaks of a tip crack however
  // small the discs (from the tip point, at 0.4 mm discs a 3-diameter zone ended 0.2 mm beyond the round end of a
  // 2 mm slot, short of them); held to `radius` back along the slot, it reaches no further along the faces than a
  // zone round the tip point did, so that a crack from mid-face stays a face crack.
  bool in_tip_zone(int k, const Vec2& x, double radius) const {
    const Vec2 outward = (k == 0 ? -1.0 : 1.0) * direction();
    return distance_to_tip(k, x) <= radius && (x - tip(k)).dot(outward) >= -radius;
  }
  // Distance from x to the slot's outline (0 inside the slot).
  double distance(const Vec2& x) const { return std::max(0.0, distance_to_line(x) - 0.5 * aperture); }
  // Whether the segment p–q crosses the flaw's line (for a closed flaw: whether a contact lies across it).
  bool crosses(const Vec2& p, const Vec2& q) const {
    const Vec2 a = tip(0), b = tip(1);
    auto side = [](const Vec2& o, const Vec2& u, const Vec2& v) { return cross(u - o, v - o); };
    const double d1 = side(a, b, p), d2 = side(a, b, q), d3 = side(p, q, a), d4 = side(p, q, b);
    // A centre exactly on the line (a lattice, a flaw through the centre) crosses it from either side alike;
    // a segment along the line does not cross it.
    if (d1 == 0 && d2 == 0) return false;
    return d1 * d2 <= 0 && d3 * d4 <= 0;
  }
};

// Where two flaws lie relative to each other, in the terms the coalescence literature uses (Wong & Einstein
// 2009): the inner tips are the closest pair of tips, the ligament the distance between them, the bridging
// angle the inclination of the line joining them (degrees from the horizontal, in [0, 180)). Overlap: of the
// flaws' horizontal extents (the plane normal to a vertical σ1), negative for a gap; spacing: the vertical
// distance between their centres.
struct FlawPairGeometry {
  int inner_tip_a = 0, inner_tip_b = 0;
  double ligament = 0, bridging_angle = 0, overlap = 0, spacing = 0;
};

inline FlawPairGeometry flaw_pair_geometry(const Flaw& a, const Flaw& b) {
  FlawPairGeometry g;
  g.ligament = 1e300;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if (const double d = (a.tip(i) - b.tip(j)).norm(); d < g.ligament) {
        g.ligament = d;
        g.inner_tip_a = i;
        g.inner_tip_b = j;
      }
  const Vec2 join = b.tip(g.inner_tip_b) - a.tip(g.inner_tip_a);
  double angle = std::atan2(join.y(), join.x()) * 180 / std::numbers::pi;
  if (angle < 0) angle += 180;
  g.bridging_angle = angle >= 180 ? 0 : angle;
  const double a_lo = std::min(a.tip(0).x(), a.tip(1).x()), a_hi = std::max(a.tip(0).x(), a.tip(1).x());
  const double b_lo = std::min(b.tip(0).x(), b.tip(1).x()), b_hi = std::max(b.tip(0).x(), b.tip(1).x());
  g.overlap = std::min(a_hi, b_hi) - std::max(a_lo, b_lo);
  g.spacing = std::abs(b.centre.y() - a.centre.y());
  return g;
}

}  // namespace rockdem
