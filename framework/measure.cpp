#include "framework/measure.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rockdem {

Extent specimen_extent(const Scene& s) {
  const Particles& p = s.particles;
  Extent e;
  if (!s.box.has_sides() || !s.box.has_platens()) {
    if (p.size() == 0) return e;
    Vec2 lo = p.pos[0], hi = p.pos[0];
    double rmax = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      lo = lo.cwiseMin(Vec2(p.pos[i].array() - p.radius[i]));
      hi = hi.cwiseMax(Vec2(p.pos[i].array() + p.radius[i]));
      rmax = std::max(rmax, p.radius[i]);
    }
    e.width = hi.x() - lo.x();
    e.height = hi.y() - lo.y();
    // A free side is measured as the mean, over slices two radii thick, of each slice's extent: one disc
    // that comes loose changes its own slice, not the specimen's width.
    auto sliced = [&](int along, double fallback) {
      const int across = 1 - along;
      const double slice = 2 * rmax, start = lo[across];
      const size_t n = std::max<size_t>(1, size_t((hi[across] - lo[across]) / slice));
      std::vector<double> mn(n, 1e300), mx(n, -1e300);
      for (size_t i = 0; i < p.size(); ++i) {
        const size_t k = std::min(n - 1, size_t((p.pos[i][across] - start) / slice));
        mn[k] = std::min(mn[k], p.pos[i][along] - p.radius[i]);
        mx[k] = std::max(mx[k], p.pos[i][along] + p.radius[i]);
      }
      double sum = 0;
      size_t used = 0;
      for (size_t k = 0; k < n; ++k)
        if (mx[k] > mn[k]) sum += mx[k] - mn[k], ++used;
      return used ? sum / double(used) : fallback;
    };
    if (!s.box.has_sides()) e.width = sliced(0, e.width);
    if (!s.box.has_platens()) e.height = sliced(1, e.height);
  }
  if (s.box.has_sides()) e.width = s.box.width(s.walls);
  if (s.box.has_platens()) e.height = s.box.height(s.walls);
  return e;
}

double support_length(const Scene& s, int wall, const Extent& e) {
  const BoundaryBox& b = s.box;
  if (wall == b.left || wall == b.right) return e.height;
  if (wall == b.top || wall == b.bottom) return e.width;
  return (s.walls[wall].b - s.walls[wall].a).norm();
}

double support_length(const Scene& s, int wall) { return support_length(s, wall, specimen_extent(s)); }

StrainReference StrainReference::of(const Scene& s) {
  StrainReference r;
  if (s.box.has_sides() || s.box.has_platens()) {
    Extent e = specimen_extent(s);
    r.width = e.width;
    r.height = e.height;
    r.valid = true;
  }
  return r;
}

double wall_stress(const Scene& s, int wall) { return wall_stress(s, wall, specimen_extent(s)); }

double wall_stress(const Scene& s, int wall, const Extent& e) {
  const Wall& w = s.walls[wall];
  double length = support_length(s, wall, e);
  if (length <= 0) return 0;
  return -w.force.dot(w.inward) / (length * s.thickness);
}

Measures measure(const Simulation& sim, const StrainReference& ref) {
  const Scene& s = sim.scene;
  const Particles& p = s.particles;
  Measures m;
  double area = 0;
  if (s.box.has_sides() || s.box.has_platens()) {
    m.box = true;
    Extent e = specimen_extent(s);
    m.width = e.width;
    m.height = e.height;
    area = m.width * m.height;
    if (ref.valid) {
      m.axial_strain = (ref.height - m.height) / ref.height;
      m.lateral_strain = (ref.width - m.width) / ref.width;
      m.volumetric_strain = m.axial_strain + m.lateral_strain;
    }
    if (s.box.has_sides()) {
      m.stress_left = wall_stress(s, s.box.left, e);
      m.stress_right = wall_stress(s, s.box.right, e);
    }
    if (s.box.has_platens()) {
      m.stress_bottom = wall_stress(s, s.box.bottom, e);
      m.stress_top = wall_stress(s, s.box.top, e);
    }
    m.axial_stress = 0.5 * (m.stress_bottom + m.stress_top);
    m.lateral_stress = 0.5 * (m.stress_left + m.stress_right);
    m.deviator = m.axial_stress - m.lateral_stress;
  } else if (p.size() > 0) {
    Vec2 lo = p.pos[0], hi = p.pos[0];
    for (size_t i = 0; i < p.size(); ++i) {
      lo = lo.cwiseMin(Vec2(p.pos[i].array() - p.radius[i]));
      hi = hi.cwiseMax(Vec2(p.pos[i].array() + p.radius[i]));
    }
    area = (hi - lo).prod();
  }
  ContactSums cs = sim.contacts->sums(s);
  if (area > 0) {
    double v = area * s.thickness;
    m.sxx = cs.stress[0][0] / v;
    m.syy = cs.stress[1][1] / v;
    m.sxy = 0.5 * (cs.stress[0][1] + cs.stress[1][0]) / v;
  }
  m.contacts = cs.particle_contacts;
  m.wall_contacts = cs.wall_contacts;
  m.coordination = p.size() ? double(2 * cs.particle_contacts + cs.wall_contacts) / double(p.size()) : 0;
  m.strain_energy = cs.strain_energy;
  double ke = 0, unbalanced = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    ke += 0.5 * p.mass[i] * p.vel[i].squaredNorm() + 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    unbalanced += p.force[i].norm();
  }
  m.kinetic_energy = ke;
  if (sim.contacts->has_bonds()) {
    BondCounts b = sim.contacts->bond_counts();
    m.bonds_intact = b.intact;
    // Every break is an event; the contact store forgets broken bonds whose discs have separated.
    m.bonds_broken = sim.events.size();
    for (const BondEvent& e : sim.events) m.released_energy += e.energy;
  }
  size_t ncontacts = cs.particle_contacts + cs.wall_contacts;
  m.unbalanced_ratio = (ncontacts > 0 && cs.sum_force > 0)
                           ? (unbalanced / double(p.size())) / (cs.sum_force / double(ncontacts))
                           : 1.0;  // nothing touches: not an equilibrium
  return m;
}

}  // namespace rockdem
