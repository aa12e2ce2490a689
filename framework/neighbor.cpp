#include "framework/neighbor.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rockdem {

void NeighborList::build(const Particles& p, const std::vector<Wall>& walls, double skin) {
  const size_t n = p.size();
  pairs_.clear();
  wall_pairs_.clear();
  ref_pos_ = p.pos;
  wall_ref_a_.clear();
  wall_ref_b_.clear();
  for (const auto& w : walls) {
    wall_ref_a_.push_back(w.a);
    wall_ref_b_.push_back(w.b);
  }
  radius_growth_ = 0;
  ++builds_;
  if (n == 0) return;

  double rmax = *std::max_element(p.radius.begin(), p.radius.end());
  Vec2 lo = p.pos[0], hi = p.pos[0];
  for (const auto& x : p.pos) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  double cell = 2 * rmax + skin;
  // A runaway particle must not make the grid huge: cap the cell count near the particle count.
  auto cells_for = [&](double c) {
    return std::pair<size_t, size_t>{size_t((hi.x() - lo.x()) / c) + 1, size_t((hi.y() - lo.y()) / c) + 1};
  };
  size_t nx = 0, ny = 0;  // not a structured binding: the lambdas below capture them (clang 14 refuses that)
  std::tie(nx, ny) = cells_for(cell);
  while (double(nx) * double(ny) > 4.0 * double(n) + 64) {
    cell *= 1.5;
    std::tie(nx, ny) = cells_for(cell);
  }
  const double inv_cell = 1.0 / cell;
  auto cell_x = [&](double x) { return std::min(nx - 1, size_t(std::max(0.0, (x - lo.x()) * inv_cell))); };
  auto cell_y = [&](double y) { return std::min(ny - 1, size_t(std::max(0.0, (y - lo.y()) * inv_cell))); };

  // Counting sort of particles into cells; within a cell particles keep ascending index.
  cell_start_.assign(nx * ny + 1, 0);
  std::vector<uint32_t> cell_of(n);
  for (size_t i = 0; i < n; ++i) {
    cell_of[i] = uint32_t(cell_y(p.pos[i].y()) * nx + cell_x(p.pos[i].x()));
    ++cell_start_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < nx * ny; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(n);
  {
    std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (size_t i = 0; i < n; ++i) cell_items_[fill[cell_of[i]]++] = uint32_t(i);
  }

  std::vector<uint32_t> found;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 xi = p.pos[i];
    const double ri = p.radius[i];
    const int32_t body = p.clump[i];
    size_t cx = cell_of[i] % nx, cy = cell_of[i] / nx;
    found.clear();
    for (size_t yy = (cy > 0 ? cy - 1 : 0); yy <= std::min(ny - 1, cy + 1); ++yy) {
      for (size_t xx = (cx > 0 ? cx - 1 : 0); xx <= std::min(nx - 1, cx + 1); ++xx) {
        size_t c = yy * nx + xx;
        for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          uint32_t j = cell_items_[k];
          if (j <= i) continue;
          if (body >= 0 && p.clump[j] == body) continue;  // members of one clump never touch each other
          double cut = ri + p.radius[j] + skin;
          if ((p.pos[j] - xi).squaredNorm() < cut * cut) found.push_back(j);
        }
      }
    }
    std::sort(found.begin(), found.end());
    for (uint32_t j : found) {
      pairs_.first.push_back(uint32_t(i));
      pairs_.second.push_back(j);
    }
  }

  // Walls test only the cells their box (an arc's bulge included, grown by the cut-off) overlaps.
  for (size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    double reach = rmax + skin;
    const WallBounds box = wall_bounds(wall);
    Vec2 blo = box.lo.array() - reach;
    Vec2 bhi = box.hi.array() + reach;
    if (bhi.x() < lo.x() - cell || bhi.y() < lo.y() - cell || blo.x() > hi.x() + cell || blo.y() > hi.y() + cell)
      continue;
    found.clear();
    for (size_t yy = cell_y(blo.y()); yy <= cell_y(bhi.y()); ++yy) {
      for (size_t xx = cell_x(blo.x()); xx <= cell_x(bhi.x()); ++xx) {
        size_t c = yy * nx + xx;
        for (uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          uint32_t j = cell_items_[k];
          double cut = p.radius[j] + skin;
          if ((closest_on_wall(wall, p.pos[j]) - p.pos[j]).squaredNorm() < cut * cut)
            found.push_back(j);
        }
      }
    }
    std::sort(found.begin(), found.end());
    for (uint32_t j : found) {
      wall_pairs_.first.push_back(uint32_t(w));
      wall_pairs_.second.push_back(j);
    }
  }
}

double NeighborList::wall_displacement(const std::vector<Wall>& walls) const {
  double d = 0;
  if (walls.size() != wall_ref_a_.size()) return 1e300;
  for (size_t w = 0; w < walls.size(); ++w)
    d = std::max({d, (walls[w].a - wall_ref_a_[w]).norm(), (walls[w].b - wall_ref_b_[w]).norm()});
  return d;
}

bool NeighborList::due(double max_particle_disp, double wall_disp, double skin) const {
  // Two particles close their gap by at most 2·max displacement (+ radius growth of both); a particle and a
  // wall by max displacement + wall displacement (+ growth of one).
  return 2 * (max_particle_disp + radius_growth_) >= skin || max_particle_disp + wall_disp + radius_growth_ >= skin;
}

}  // namespace rockdem
