#pragma once
// A pre-compressed 1D chain of equal discs between two fixed walls: every contact carries load, so the
// no-tension springs act in both directions and the chain is the linear lattice of the closed forms.
#include "support.hpp"

namespace rockdem::test {

struct Chain {
  Simulation sim;
  double k, m, spacing;
};

inline void build_chain(Chain& c, int n, double k, double precompression) {
  const double r = 0.5;
  c.k = k;
  c.m = 1.0;
  c.spacing = 2 * r - precompression;
  c.sim.contacts = make_law("linear", "{kn: " + std::to_string(k) + ", ks: 0, friction: 0}");
  Particles& p = c.sim.scene.particles;
  for (int i = 0; i < n; ++i) p.add(Vec2(c.spacing * i, 0), r);
  Material mat{1.0 / (std::numbers::pi * r * r), MassModel::disc};
  assign_masses(p, mat, 1.0);
  // Walls a wall-contact overlap of precompression away from the end discs.
  const double left = -r + precompression, right = c.spacing * (n - 1) + r - precompression;
  auto wall = [](const char* name, double x, double inward) {
    Wall w;
    w.name = name;
    w.a = Vec2(x, -2);
    w.b = Vec2(x, 2);
    w.inward = Vec2(inward, 0);
    return w;
  };
  c.sim.scene.walls = {wall("left", left, 1), wall("right", right, -1)};
  c.sim.scene.local_damping = 0;
}

}  // namespace rockdem::test
