#include "components/analysis/homogeneity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/measure.hpp"

namespace rockdem::analysis {

double contact_tolerance(double gap) { return gap > 0 ? gap : 1e-12; }

std::vector<DiscContact> find_contacts(const std::vector<Vec2>& pos, const std::vector<double>& radius,
                                       const std::vector<Wall>& walls, double gap) {
  const double tol = contact_tolerance(gap);
  std::vector<DiscContact> out;
  const size_t n = pos.size();
  if (n == 0) return out;
  Vec2 lo = pos[0], hi = pos[0];
  double rmax = 0;
  for (size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(pos[i]);
    hi = hi.cwiseMax(pos[i]);
    rmax = std::max(rmax, radius[i]);
  }
  // Cells as wide as the largest possible centre distance of a pair in contact: only neighbouring cells.
  const double cell = 2 * rmax + tol;
  const size_t nx = size_t((hi.x() - lo.x()) / cell) + 1, ny = size_t((hi.y() - lo.y()) / cell) + 1;
  std::vector<std::vector<uint32_t>> grid(nx * ny);
  auto cell_of = [&](const Vec2& x) {
    return std::pair<size_t, size_t>{std::min(nx - 1, size_t((x.x() - lo.x()) / cell)),
                                     std::min(ny - 1, size_t((x.y() - lo.y()) / cell))};
  };
  for (uint32_t i = 0; i < n; ++i) {
    auto [cx, cy] = cell_of(pos[i]);
    grid[cy * nx + cx].push_back(i);
  }
  std::vector<uint32_t> near;
  for (uint32_t i = 0; i < n; ++i) {
    auto [cx, cy] = cell_of(pos[i]);
    near.clear();
    for (size_t yy = cy > 0 ? cy - 1 : 0; yy <= std::min(ny - 1, cy + 1); ++yy)
      for (size_t xx = cx > 0 ? cx - 1 : 0; xx <= std::min(nx - 1, cx + 1); ++xx)
        for (uint32_t j : grid[yy * nx + xx])
          if (j > i) near.push_back(j);
    std::sort(near.begin(), near.end());
    for (uint32_t j : near) {
      const Vec2 d = pos[j] - pos[i];
      const double dist = d.norm();
      if (dist - radius[i] - radius[j] < tol) out.push_back({i, int64_t(j), -1, dist > 0 ? Vec2(d / dist) : Vec2(1, 0)});
    }
    for (size_t w = 0; w < walls.size(); ++w) {
      const Vec2 d = closest_on_wall(walls[w], pos[i]) - pos[i];
      const double dist = d.norm();
      if (dist - radius[i] < tol) out.push_back({i, -1, int(w), dist > 0 ? Vec2(d / dist) : Vec2(1, 0)});
    }
  }
  return out;
}

std::vector<int> contact_counts(size_t discs, const std::vector<DiscContact>& contacts) {
  std::vector<int> c(discs, 0);
  for (const DiscContact& k : contacts) {
    ++c[k.i];
    if (k.j >= 0) ++c[size_t(k.j)];
  }
  return c;
}

Fabric contact_fabric(const std::vector<Vec2>& normals) {
  Fabric f;
  f.contacts = normals.size();
  if (normals.empty()) return f;
  for (const Vec2& n : normals) {
    f.fxx += n.x() * n.x();
    f.fyy += n.y() * n.y();
    f.fxy += n.x() * n.y();
  }
  const double N = double(normals.size());
  f.fxx /= N;
  f.fyy /= N;
  f.fxy /= N;
  const double mean = 0.5 * (f.fxx + f.fyy);
  const double radius = std::hypot(0.5 * (f.fxx - f.fyy), f.fxy);
  const double l1 = mean + radius, l2 = mean - radius;
  f.anisotropy = l1 + l2 > 0 ? 2 * (l1 - l2) / (l1 + l2) : 0;
  double deg = 0.5 * std::atan2(2 * f.fxy, f.fxx - f.fyy) * 180 / std::numbers::pi;
  if (deg < 0) deg += 180;
  // An isotropic fabric has no principal direction; 0 rather than the angle rounding noise points to.
  f.direction_deg = radius > 1e-12 ? deg : 0;
  return f;
}

Spread spread_of(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  for (double v : values) s.mean += v;
  s.mean /= double(values.size());
  for (double v : values) s.stddev += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(s.stddev / double(values.size()));
  return s;
}

namespace {

RegionStats region_stats(const HomogeneityInput& in, const Vec2& lo, const Vec2& hi, const std::vector<DiscContact>& contacts,
                         const std::vector<int>& counts, const std::vector<int>& bonds) {
  const auto& pos = *in.pos;
  const auto& rad = *in.radius;
  RegionStats s;
  s.lo = lo;
  s.hi = hi;
  double solid = 0;
  size_t particle_contacts = 0, floaters = 0, bond_ends = 0;
  std::vector<char> inside(pos.size(), 0);
  for (size_t i = 0; i < pos.size(); ++i) {
    solid += disc_area_in_rectangle(pos[i], rad[i], lo, hi);
    // Half-open, so that a disc on a shared edge belongs to one region only.
    inside[i] = pos[i].x() >= lo.x() && pos[i].x() < hi.x() && pos[i].y() >= lo.y() && pos[i].y() < hi.y();
    if (!inside[i]) continue;
    ++s.discs;
    if (counts[i] < in.min_contacts) ++floaters;
    bond_ends += size_t(bonds[i]);
  }
  std::vector<Vec2> normals;
  for (const DiscContact& k : contacts) {
    if (k.j < 0) continue;
    const int ends = inside[k.i] + inside[size_t(k.j)];
    particle_contacts += size_t(ends);
    if (ends) normals.push_back(k.normal);
  }
  const double area = (hi.x() - lo.x()) * (hi.y() - lo.y());
  s.porosity = area > 0 ? 1 - solid / area : 0;
  if (s.discs) {
    s.coordination = double(particle_contacts) / double(s.discs);
    s.floater_fraction = double(floaters) / double(s.discs);
    s.bonds_per_disc = double(bond_ends) / double(s.discs);
  }
  s.fabric = contact_fabric(normals);
  return s;
}

}  // namespace

Homogeneity measure_homogeneity(const HomogeneityInput& in) {
  Homogeneity h;
  h.min_contacts = in.min_contacts;
  h.gap = in.gap;
  const size_t n = in.pos->size();
  const std::vector<DiscContact> contacts = find_contacts(*in.pos, *in.radius, in.walls, in.gap);
  const std::vector<int> counts = contact_counts(n, contacts);
  std::vector<int> bonds(n, 0);
  for (const auto& [i, j] : in.bonds) {
    ++bonds[i];
    ++bonds[j];
  }
  for (int c : counts) {
    if (c < in.min_contacts) ++h.floaters;
    if (c == 0) ++h.isolated;
  }
  // The whole rectangle, closed on its top and right edges so that every disc inside counts.
  const Vec2 eps(1e-12 * (in.hi.x() - in.lo.x()), 1e-12 * (in.hi.y() - in.lo.y()));
  h.whole = region_stats(in, in.lo, Vec2(in.hi + eps), contacts, counts, bonds);
  h.whole.hi = in.hi;
  const double w = in.hi.x() - in.lo.x(), ht = in.hi.y() - in.lo.y();
  std::vector<double> lp, lc, gp, gc;
  for (int k = 0; k < in.layers; ++k) {
    const Vec2 lo(in.lo.x(), in.lo.y() + ht * k / in.layers);
    const Vec2 hi(in.hi.x() + eps.x(), k + 1 == in.layers ? in.hi.y() + eps.y() : in.lo.y() + ht * (k + 1) / in.layers);
    h.layers.push_back(region_stats(in, lo, hi, contacts, counts, bonds));
    lp.push_back(h.layers.back().porosity);
    lc.push_back(h.layers.back().coordination);
  }
  h.grid_columns = in.grid_columns;
  h.grid_rows = in.grid_rows;
  for (int r = 0; r < in.grid_rows; ++r)
    for (int c = 0; c < in.grid_columns; ++c) {
      const Vec2 lo(in.lo.x() + w * c / in.grid_columns, in.lo.y() + ht * r / in.grid_rows);
      const Vec2 hi(c + 1 == in.grid_columns ? in.hi.x() + eps.x() : in.lo.x() + w * (c + 1) / in.grid_columns,
                    r + 1 == in.grid_rows ? in.hi.y() + eps.y() : in.lo.y() + ht * (r + 1) / in.grid_rows);
      h.grid.push_back(region_stats(in, lo, hi, contacts, counts, bonds));
      gp.push_back(h.grid.back().porosity);
      gc.push_back(h.grid.back().coordination);
    }
  h.layer_porosity = spread_of(lp);
  h.layer_coordination = spread_of(lc);
  h.grid_porosity = spread_of(gp);
  h.grid_coordination = spread_of(gc);
  return h;
}

}  // namespace rockdem::analysis
