#include "framework/measure.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rockdem {

namespace {

// A mean trimmed of the largest and smallest tenth: a disc that comes loose from a free side (an unbonded disc
// the walls held) moves its own slice or pair, and a plain mean would carry that jump into the lateral strain,
// while a median would not see the specimen bulge.
double trimmed_mean(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const size_t cut = v.size() / 10;
  double sum = 0;
  for (size_t k = cut; k < v.size() - cut; ++k) sum += v[k];
  return sum / double(v.size() - 2 * cut);
}

}  // namespace

Bounds specimen_bounds(const Scene& s) {
  if (s.box.valid())
    return {Vec2(face_point(s.walls[s.box.left]).x(), face_point(s.walls[s.box.bottom]).y()),
            Vec2(face_point(s.walls[s.box.right]).x(), face_point(s.walls[s.box.top]).y())};
  const Particles& p = s.particles;
  Bounds b{Vec2(1e300, 1e300), Vec2(-1e300, -1e300)};
  for (size_t i = 0; i < p.size(); ++i) {
    b.lo = b.lo.cwiseMin(Vec2(p.pos[i].array() - p.radius[i]));
    b.hi = b.hi.cwiseMax(Vec2(p.pos[i].array() + p.radius[i]));
  }
  return b;
}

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
    // A free side is measured slice by slice (slices two radii thick), each slice's extent.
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
      std::vector<double> widths;
      for (size_t k = 0; k < n; ++k)
        if (mx[k] > mn[k]) widths.push_back(mx[k] - mn[k]);
      return widths.empty() ? fallback : trimmed_mean(widths);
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

namespace {

// The outermost disc on each side of every slice across `along` (0: slices stacked in y, widths along x).
void boundary_discs(const Particles& p, int along, std::vector<uint32_t>& low, std::vector<uint32_t>& high) {
  const int across = 1 - along;
  double lo = 1e300, hi = -1e300, rmax = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    lo = std::min(lo, p.pos[i][across] - p.radius[i]);
    hi = std::max(hi, p.pos[i][across] + p.radius[i]);
    rmax = std::max(rmax, p.radius[i]);
  }
  const double slice = 2 * rmax;
  const size_t n = std::max<size_t>(1, size_t((hi - lo) / slice));
  std::vector<int64_t> mn(n, -1), mx(n, -1);
  for (uint32_t i = 0; i < p.size(); ++i) {
    const size_t k = std::min(n - 1, size_t((p.pos[i][across] - lo) / slice));
    if (mn[k] < 0 || p.pos[i][along] - p.radius[i] < p.pos[mn[k]][along] - p.radius[mn[k]]) mn[k] = i;
    if (mx[k] < 0 || p.pos[i][along] + p.radius[i] > p.pos[mx[k]][along] + p.radius[mx[k]]) mx[k] = i;
  }
  for (size_t k = 0; k < n; ++k)
    if (mn[k] >= 0 && mn[k] != mx[k]) low.push_back(uint32_t(mn[k])), high.push_back(uint32_t(mx[k]));
}

// Mean extent between the followed pairs (trimmed).
double followed_extent(const Particles& p, int along, const std::vector<uint32_t>& low, const std::vector<uint32_t>& high) {
  std::vector<double> w;
  for (size_t k = 0; k < low.size(); ++k)
    w.push_back(p.pos[high[k]][along] + p.radius[high[k]] - (p.pos[low[k]][along] - p.radius[low[k]]));
  return w.empty() ? 0 : trimmed_mean(w);
}

// Walls where there are walls, the followed discs on free sides; the sliced extent only for a free side the
// reference does not follow.
Extent extent_from(const Scene& s, const StrainReference& ref) {
  const bool width_free = !s.box.has_sides() && ref.left.empty(), height_free = !s.box.has_platens() && ref.bottom.empty();
  Extent e = width_free || height_free ? specimen_extent(s) : Extent{};
  if (s.box.has_sides()) e.width = s.box.width(s.walls);
  else if (!ref.left.empty()) e.width = followed_extent(s.particles, 0, ref.left, ref.right);
  if (s.box.has_platens()) e.height = s.box.height(s.walls);
  else if (!ref.bottom.empty()) e.height = followed_extent(s.particles, 1, ref.bottom, ref.top);
  return e;
}

}  // namespace

Bounds interior_rectangle(const Particles& p, const Vec2& lo, const Vec2& hi) {
  double sum_d = 0;
  for (size_t i = 0; i < p.size(); ++i) sum_d += 2 * p.radius[i];
  const double d = p.size() ? sum_d / double(p.size()) : 0;
  const Vec2 size = hi - lo;
  const Vec2 margin(std::max(interior_margin_fraction * size.x(), interior_margin_diameters * d),
                    std::max(interior_margin_fraction * size.y(), interior_margin_diameters * d));
  return {lo + margin, hi - margin};
}

std::vector<uint32_t> interior_discs(const Particles& p, const Vec2& lo, const Vec2& hi) {
  std::vector<uint32_t> out;
  if (p.size() == 0) return out;
  const Bounds in = interior_rectangle(p, lo, hi);
  for (uint32_t i = 0; i < p.size(); ++i) {
    const Vec2& x = p.pos[i];
    if (x.x() > in.lo.x() && x.x() < in.hi.x() && x.y() > in.lo.y() && x.y() < in.hi.y()) out.push_back(i);
  }
  return out;
}

double disc_area_in_rectangle(const Vec2& c, double r, const Vec2& lo, const Vec2& hi) {
  if (c.x() - r >= lo.x() && c.x() + r <= hi.x() && c.y() - r >= lo.y() && c.y() + r <= hi.y()) return M_PI * r * r;
  if (c.x() + r <= lo.x() || c.x() - r >= hi.x() || c.y() + r <= lo.y() || c.y() - r >= hi.y()) return 0;
  // Vertical chords at x = c_x − r·cos θ, over the θ whose x lies inside the rectangle, clipped to it in y:
  // dA = chord·r·sin θ·dθ has no square-root end singularity in θ and the y clipping only kinks it, so the
  // midpoint rule converges as h² (relative error below 1e-6 at 512 points for a disc cut by one or two edges).
  auto angle = [&](double x) { return std::acos(std::clamp((c.x() - x) / r, -1.0, 1.0)); };
  const double from = angle(lo.x()), to = angle(hi.x());
  constexpr int n = 512;
  const double h = (to - from) / n;
  double area = 0;
  for (int k = 0; k < n; ++k) {
    const double t = from + (k + 0.5) * h, half = r * std::sin(t);
    const double chord = std::min(hi.y(), c.y() + half) - std::max(lo.y(), c.y() - half);
    if (chord > 0) area += chord * half;
  }
  return area * h;
}

AffineFit fit_affine(const std::vector<Vec2>& X, const std::vector<Vec2>& x) {
  AffineFit f;
  const size_t n = std::min(X.size(), x.size());
  if (n < 3) return f;
  // Centred sums, in index order (deterministic): G = (Σ u′X′ᵀ)(Σ X′X′ᵀ)⁻¹, c = ū − G·X̄.
  Vec2 mX = Vec2::Zero(), mu = Vec2::Zero();
  for (size_t k = 0; k < n; ++k) mX += X[k], mu += x[k] - X[k];
  mX /= double(n), mu /= double(n);
  double sxx = 0, sxy = 0, syy = 0, uxX = 0, uxY = 0, uyX = 0, uyY = 0;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 d = X[k] - mX, u = x[k] - X[k] - mu;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
    uxX += u.x() * d.x(), uxY += u.x() * d.y(), uyX += u.y() * d.x(), uyY += u.y() * d.y();
  }
  const double det = sxx * syy - sxy * sxy;
  if (!(det > 1e-12 * (sxx + syy) * (sxx + syy))) return f;  // the points lie (nearly) in a line
  const double ixx = syy / det, ixy = -sxy / det, iyy = sxx / det;
  f.gxx = uxX * ixx + uxY * ixy, f.gxy = uxX * ixy + uxY * iyy;
  f.gyx = uyX * ixx + uyY * ixy, f.gyy = uyX * ixy + uyY * iyy;
  f.cx = mu.x() - (f.gxx * mX.x() + f.gxy * mX.y());
  f.cy = mu.y() - (f.gyx * mX.x() + f.gyy * mX.y());
  f.valid = true;
  return f;
}

void measure_interior(const Scene& s, const StrainReference& ref, Measures& m) {
  if (ref.interior.size() < interior_min_discs || ref.interior.size() != ref.interior_pos.size()) return;
  std::vector<Vec2> now(ref.interior.size());
  for (size_t k = 0; k < ref.interior.size(); ++k) now[k] = s.particles.pos[ref.interior[k]];
  const AffineFit f = fit_affine(ref.interior_pos, now);
  if (!f.valid) return;
  // Axial is y (the platens'), lateral x; compression positive.
  m.interior_axial_strain = -f.gyy;
  m.interior_lateral_strain = -f.gxx;
  m.interior_shear_strain = -0.5 * (f.gxy + f.gyx);
  m.interior_count = ref.interior.size();
}

void measure_interior(const Simulation& sim, const StrainReference& ref, Measures& m) {
  measure_interior(sim.scene, ref, m);
  if (!std::isfinite(m.interior_axial_strain) || !(ref.interior_area > 0)) return;
  std::vector<double> per_disc;
  sim.contacts->sums(sim.scene, &per_disc);
  double sxx = 0, syy = 0;
  for (uint32_t i : ref.interior) sxx += per_disc[4 * size_t(i)], syy += per_disc[4 * size_t(i) + 3];
  // The area now: the reference area strained by the interior's own affine fit (ε compression positive).
  const double area = ref.interior_area * (1 - m.interior_axial_strain) * (1 - m.interior_lateral_strain);
  const double v = area * sim.scene.thickness;
  m.interior_axial_stress = syy / v;
  m.interior_lateral_stress = sxx / v;
}

StrainReference StrainReference::of(const Scene& s) {
  StrainReference r;
  if (s.particles.size() == 0) return r;
  const Bounds b = specimen_bounds(s);
  r.interior = interior_discs(s.particles, b.lo, b.hi);
  for (uint32_t i : r.interior) r.interior_pos.push_back(s.particles.pos[i]);
  if (!r.interior.empty()) {
    const Particles& p = s.particles;
    const Bounds in = interior_rectangle(p, b.lo, b.hi);
    double solid = 0, own = 0;
    for (size_t i = 0; i < p.size(); ++i) solid += disc_area_in_rectangle(p.pos[i], p.radius[i], in.lo, in.hi);
    for (uint32_t i : r.interior) own += M_PI * p.radius[i] * p.radius[i];
    const double rect = (in.hi - in.lo).prod();
    if (solid > 0 && rect > 0) r.interior_area = own * rect / solid;
  }
  if (!s.box.has_sides()) boundary_discs(s.particles, 0, r.left, r.right);
  if (!s.box.has_platens()) boundary_discs(s.particles, 1, r.bottom, r.top);
  const Extent e = extent_from(s, r);
  r.width = e.width;
  r.height = e.height;
  r.valid = true;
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
  if (s.box.has_sides() || s.box.has_platens() || ref.valid) {
    m.box = true;
    const Extent e = ref.valid ? extent_from(s, ref) : specimen_extent(s);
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
    m.load = m.deviator;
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
  m.max_overlap_ratio = cs.max_overlap_ratio;
  double ke = 0, unbalanced = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.clump[i] >= 0) continue;  // a clump's members are counted as its body, below
    ke += 0.5 * p.mass[i] * p.vel[i].squaredNorm() + 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
    // A held component's force is a support's reaction, not an imbalance: counting it, a clamped or gripped
    // specimen could never reach equilibrium. A disc held in translation but free to turn is balanced only
    // when its torque is, so that counts instead (as a force at its rim).
    const uint8_t held = p.fixed[i];
    if (!held) unbalanced += p.force[i].norm();
    else if ((held & (fix_x | fix_y)) == (fix_x | fix_y)) unbalanced += held & fix_rotation ? 0.0 : std::abs(p.torque[i]) / p.radius[i];
    else unbalanced += Vec2(held & fix_x ? 0.0 : p.force[i].x(), held & fix_y ? 0.0 : p.force[i].y()).norm();
  }
  // A clump balances as one body: its members' forces are not each zero at rest, their sum and the torque
  // about the centroid are (the torque counted as a force at the clump's reach).
  const Clumps& cl = s.clumps;
  size_t bodies = p.size();
  for (size_t c = 0; c < cl.size(); ++c) {
    bodies -= cl.member_count(c) - 1;
    ke += 0.5 * cl.mass[c] * cl.vel[c].squaredNorm() + 0.5 * cl.inertia[c] * cl.omega[c] * cl.omega[c];
    const uint8_t held = cl.fixed[c];
    const double turn = held & fix_rotation ? 0.0 : std::abs(cl.torque[c]) / cl.reach[c];
    if (!held) unbalanced += cl.force[c].norm() + turn;
    else if ((held & (fix_x | fix_y)) == (fix_x | fix_y)) unbalanced += turn;
    else unbalanced += Vec2(held & fix_x ? 0.0 : cl.force[c].x(), held & fix_y ? 0.0 : cl.force[c].y()).norm() + turn;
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
                           ? (unbalanced / double(bodies)) / (cs.sum_force / double(ncontacts))
                           : 1.0;  // nothing touches: not an equilibrium
  return m;
}

Measures measure(const Simulation& sim, const StrainReference& ref, const std::vector<Controller*>& controllers) {
  Measures m = measure(sim, ref);
  for (const Controller* c : controllers) c->annotate(sim.scene, m);
  return m;
}

}  // namespace rockdem
