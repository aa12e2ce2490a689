#include "framework/clumps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "framework/errors.hpp"

namespace rockdem {

namespace {

constexpr double two_pi = 2 * std::numbers::pi;

// Eight-point Gauss–Legendre on [-1, 1]. On an arc of at most π/8 the integrands below (trigonometric
// polynomials of degree ≤ 4) are integrated to round-off.
constexpr double gl_x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                            0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double gl_w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                            0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// Adds the boundary integrals of Green's theorem along the counter-clockwise arc [t0, t1] of circle (c, r):
// area = ∮ x dy, first moments ∮ x²/2 dy and −∮ y²/2 dx, polar moment ∮ x³/3 dy − ∮ y³/3 dx.
void add_arc(const Vec2& c, double r, double t0, double t1, double out[4]) {
  const int pieces = std::max(1, int(std::ceil((t1 - t0) / (std::numbers::pi / 8))));
  const double h = (t1 - t0) / pieces;
  for (int k = 0; k < pieces; ++k) {
    const double mid = t0 + (k + 0.5) * h;
    for (int q = 0; q < 8; ++q) {
      const double t = mid + 0.5 * h * gl_x[q], w = 0.5 * h * gl_w[q];
      const double ct = std::cos(t), st = std::sin(t);
      const double x = c.x() + r * ct, y = c.y() + r * st;
      const double dx = -r * st, dy = r * ct;
      out[0] += w * x * dy;
      out[1] += w * 0.5 * x * x * dy;
      out[2] -= w * 0.5 * y * y * dx;
      out[3] += w * (x * x * x * dy - y * y * y * dx) / 3.0;
    }
  }
}

// The rotation (cos θ, sin θ) turned by a further `turn`: for the small turns of a step by the series of
// cos and sin to the term that is below round-off there (|turn| < 0.01: the next term is under 2e-15), then
// brought back to unit length, so that no sine or cosine is evaluated per clump and step.
inline Vec2 compose(const Vec2& q, double turn) {
  double c, s;
  if (std::abs(turn) < 0.01) {
    const double t2 = turn * turn;
    c = 1 - t2 * (0.5 - t2 * (1.0 / 24 - t2 / 720));
    s = turn * (1 - t2 * (1.0 / 6 - t2 * (1.0 / 120 - t2 / 5040)));
  } else {
    c = std::cos(turn), s = std::sin(turn);
  }
  Vec2 r(q.x() * c - q.y() * s, q.y() * c + q.x() * s);
  return r * (0.5 * (3 - r.squaredNorm()));  // one Newton step towards |r| = 1
}

}  // namespace

UnionProperties union_properties(const std::vector<Circle>& circles) {
  UnionProperties u;
  if (circles.empty()) return u;
  // Integrated about the first centre, where the coordinates are small, then moved to the centroid.
  const Vec2 origin = circles[0].centre;
  double sums[4] = {0, 0, 0, 0};
  const size_t n = circles.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 ci = circles[i].centre - origin;
    const double ri = circles[i].radius;
    std::vector<std::pair<double, double>> covered;
    bool hidden = false;
    for (size_t j = 0; j < n && !hidden; ++j) {
      if (j == i) continue;
      const Vec2 cj = circles[j].centre - origin;
      const double rj = circles[j].radius;
      const double d = (cj - ci).norm();
      if (d >= ri + rj) continue;
      // Inside another circle: no boundary of its own (of two identical circles, the first one keeps it).
      if (d + ri < rj || (d + ri == rj && (ri < rj || j < i))) {
        hidden = true;
        continue;
      }
      if (d + rj <= ri) continue;  // the other lies inside this one
      const double phi = std::atan2(cj.y() - ci.y(), cj.x() - ci.x());
      const double alpha = std::acos(std::clamp((ri * ri + d * d - rj * rj) / (2 * ri * d), -1.0, 1.0));
      double a = phi - alpha, b = phi + alpha;
      a -= two_pi * std::floor(a / two_pi);
      b = a + 2 * alpha;
      if (b > two_pi) {
        covered.push_back({a, two_pi});
        covered.push_back({0, b - two_pi});
      } else {
        covered.push_back({a, b});
      }
    }
    if (hidden) continue;
    std::sort(covered.begin(), covered.end());
    double t = 0;
    for (const auto& [a, b] : covered) {
      if (a > t) add_arc(ci, ri, t, a, sums);
      t = std::max(t, b);
    }
    if (t < two_pi) add_arc(ci, ri, t, two_pi, sums);
  }
  u.area = sums[0];
  const Vec2 c(sums[1] / sums[0], sums[2] / sums[0]);
  u.centroid = origin + c;
  u.polar_moment = sums[3] - u.area * c.squaredNorm();
  return u;
}

uint32_t add_clump(Particles& p, Clumps& cl, const std::vector<uint32_t>& members, double density, double thickness,
                   double join_gap) {
  if (members.empty()) throw ConfigError("a clump needs at least one member disc");
  std::vector<Circle> circles;
  for (uint32_t i : members) {
    if (i >= p.size()) throw ConfigError("clump member " + std::to_string(i) + " is not a particle");
    if (p.clump[i] >= 0) throw ConfigError("particle " + std::to_string(i) + " is already a member of a clump");
    circles.push_back({p.pos[i], p.radius[i]});
  }
  // One body: every member reaches every other through members that overlap or touch.
  std::vector<uint8_t> reached(members.size(), 0);
  std::vector<size_t> frontier{0};
  reached[0] = 1;
  while (!frontier.empty()) {
    const size_t a = frontier.back();
    frontier.pop_back();
    for (size_t b = 0; b < members.size(); ++b)
      if (!reached[b] && (circles[a].centre - circles[b].centre).norm() <= circles[a].radius + circles[b].radius + join_gap) {
        reached[b] = 1;
        frontier.push_back(b);
      }
  }
  if (std::find(reached.begin(), reached.end(), 0) != reached.end())
    throw ConfigError("a clump's members must overlap or touch (or lie within its join gap) so that they form one body");
  const UnionProperties u = union_properties(circles);
  const uint32_t c = uint32_t(cl.size());
  if (cl.first.empty()) cl.first.push_back(0);
  Vec2 v = Vec2::Zero();
  for (uint32_t i : members) {
    cl.members.push_back(i);
    cl.offset.push_back(p.pos[i] - u.centroid);
    cl.angle_offset.push_back(p.angle[i]);
    p.clump[i] = int32_t(c);
    v += p.vel[i];
  }
  cl.first.push_back(uint32_t(cl.members.size()));
  cl.pos.push_back(u.centroid);
  cl.vel.push_back(v / double(members.size()));
  cl.force.push_back(Vec2::Zero());
  cl.angle.push_back(0);
  cl.rotation.push_back(Vec2(1, 0));
  cl.omega.push_back(0);
  cl.torque.push_back(0);
  cl.mass.push_back(density * thickness * u.area);
  cl.inertia.push_back(density * thickness * u.polar_moment);
  cl.fixed.push_back(0);
  cl.inv_mass.push_back(1.0 / cl.mass.back());
  cl.inv_inertia.push_back(1.0 / cl.inertia.back());
  double reach = 0;
  for (size_t k = 0; k < members.size(); ++k) reach = std::max(reach, cl.offset[cl.first[c] + k].norm() + circles[k].radius);
  cl.reach.push_back(reach);
  place_members(p, cl);
  return c;
}

std::vector<uint32_t> whole_bodies(const Particles& p, const Clumps& cl, const std::vector<uint32_t>& keep) {
  if (cl.empty()) return keep;
  std::vector<uint8_t> kept(p.size(), 0);
  for (uint32_t i : keep) kept[i] = 1;
  std::vector<uint8_t> clump_whole(cl.size(), 1);
  for (size_t c = 0; c < cl.size(); ++c)
    for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) clump_whole[c] &= kept[cl.members[k]];
  std::vector<uint32_t> out;
  for (uint32_t i : keep)
    if (p.clump[i] < 0 || clump_whole[size_t(p.clump[i])]) out.push_back(i);
  return out;
}

void remove_particles(Particles& p, Clumps& cl, const std::vector<uint32_t>& keep_in) {
  const std::vector<uint32_t> keep = whole_bodies(p, cl, keep_in);
  std::vector<int64_t> new_index(p.size(), -1);
  for (size_t k = 0; k < keep.size(); ++k) new_index[keep[k]] = int64_t(k);
  p.permute(keep);
  if (cl.empty()) return;
  Clumps out;
  out.first.push_back(0);
  std::vector<int32_t> new_clump(cl.size(), -1);
  for (size_t c = 0; c < cl.size(); ++c) {
    if (new_index[cl.members[cl.first[c]]] < 0) continue;  // removed whole
    new_clump[c] = int32_t(out.size());
    for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) {
      out.members.push_back(uint32_t(new_index[cl.members[k]]));
      out.offset.push_back(cl.offset[k]);
      out.angle_offset.push_back(cl.angle_offset[k]);
    }
    out.first.push_back(uint32_t(out.members.size()));
    out.pos.push_back(cl.pos[c]);
    out.vel.push_back(cl.vel[c]);
    out.force.push_back(cl.force[c]);
    out.angle.push_back(cl.angle[c]);
    out.rotation.push_back(cl.rotation[c]);
    out.omega.push_back(cl.omega[c]);
    out.torque.push_back(cl.torque[c]);
    out.mass.push_back(cl.mass[c]);
    out.inertia.push_back(cl.inertia[c]);
    out.fixed.push_back(cl.fixed[c]);
  }
  for (int32_t& c : p.clump)
    if (c >= 0) c = new_clump[size_t(c)];
  cl = std::move(out);
  cl.refresh(p);
}

double clump_area(const Particles& p, const Clumps& cl, size_t c) {
  std::vector<Circle> members;
  for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) members.push_back({p.pos[cl.members[k]], p.radius[cl.members[k]]});
  return union_properties(members).area;
}

void Clumps::refresh(const Particles& p) {
  inv_mass.resize(size());
  inv_inertia.resize(size());
  reach.assign(size(), 0.0);
  for (size_t c = 0; c < size(); ++c) {
    inv_mass[c] = 1.0 / mass[c];
    inv_inertia[c] = 1.0 / inertia[c];
    for (uint32_t k = first[c]; k < first[c + 1]; ++k) reach[c] = std::max(reach[c], offset[k].norm() + p.radius[members[k]]);
  }
}

void place_members(Particles& p, const Clumps& cl) {
  for (size_t c = 0; c < cl.size(); ++c) {
    const double cs = cl.rotation[c].x(), sn = cl.rotation[c].y();
    for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) {
      const uint32_t i = cl.members[k];
      const Vec2 d(cs * cl.offset[k].x() - sn * cl.offset[k].y(), sn * cl.offset[k].x() + cs * cl.offset[k].y());
      p.pos[i] = cl.pos[c] + d;
      p.vel[i] = cl.vel[c] + cl.omega[c] * perp(d);
      p.omega[i] = cl.omega[c];
      p.angle[i] = cl.angle[c] + cl.angle_offset[k];
    }
  }
}

MotionStats integrate_clumps(Particles& p, Clumps& cl, double dt, double alpha, const Vec2* ref, int threads) {
  double max_disp2 = 0, max_step2 = 0;
  long not_finite = 0;
  const long n = long(cl.size());
  if (cl.inv_mass.size() != cl.size()) cl.refresh(p);
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : max_disp2, max_step2) reduction(+ : not_finite) if (threads > 1)
  for (long c = 0; c < n; ++c) {
    const uint32_t k0 = cl.first[size_t(c)], k1 = cl.first[size_t(c) + 1];
    const Vec2 x = cl.pos[size_t(c)];
    Vec2 f = Vec2::Zero();
    double t = 0;
    uint8_t fixed = 0;
    Vec2 imposed = Vec2::Zero();
    double imposed_omega = 0;
    for (uint32_t k = k0; k < k1; ++k) {
      const uint32_t i = cl.members[k];
      f += p.force[i];
      t += p.torque[i] + cross(p.pos[i] - x, p.force[i]);
      // A controller holds a clump by holding any of its members: the first held member's velocity is the
      // clump's in that direction.
      const uint8_t h = p.fixed[i] & ~fixed;
      if (h & fix_x) imposed.x() = p.vel[i].x();
      if (h & fix_y) imposed.y() = p.vel[i].y();
      if (h & fix_rotation) imposed_omega = p.omega[i];
      fixed |= p.fixed[i];
    }
    cl.force[size_t(c)] = f;
    cl.torque[size_t(c)] = t;
    cl.fixed[size_t(c)] = fixed;
    const double inv_m = cl.inv_mass[size_t(c)], inv_i = cl.inv_inertia[size_t(c)];
    Vec2 v = cl.vel[size_t(c)];
    v.x() = fixed & fix_x ? imposed.x() : v.x() + damped(f.x(), v.x(), alpha) * inv_m * dt;
    v.y() = fixed & fix_y ? imposed.y() : v.y() + damped(f.y(), v.y(), alpha) * inv_m * dt;
    double w = cl.omega[size_t(c)];
    w = fixed & fix_rotation ? imposed_omega : w + damped(t, w, alpha) * inv_i * dt;
    cl.vel[size_t(c)] = v;
    cl.omega[size_t(c)] = w;
    const Vec2 xn = x + v * dt;
    cl.pos[size_t(c)] = xn;
    const double turn = w * dt;
    const double a = cl.angle[size_t(c)] + turn;
    cl.angle[size_t(c)] = a;
    const Vec2 q = compose(cl.rotation[size_t(c)], turn);
    cl.rotation[size_t(c)] = q;
    const double cs = q.x(), sn = q.y();
    for (uint32_t k = k0; k < k1; ++k) {
      const uint32_t i = cl.members[k];
      const Vec2 d(cs * cl.offset[k].x() - sn * cl.offset[k].y(), sn * cl.offset[k].x() + cs * cl.offset[k].y());
      p.pos[i] = xn + d;
      p.vel[i] = v + w * perp(d);
      p.omega[i] = w;
      p.angle[i] = a + cl.angle_offset[k];
      max_disp2 = std::max(max_disp2, (p.pos[i] - ref[i]).squaredNorm());
    }
    // No member moves further in a step than the centroid's step plus the rotation's arc at its reach.
    const double step = (v.norm() + std::abs(w) * cl.reach[size_t(c)]) * dt;
    max_step2 = std::max(max_step2, step * step);
    not_finite += !std::isfinite(step);
  }
  return {max_disp2, max_step2, not_finite};
}

}  // namespace rockdem
