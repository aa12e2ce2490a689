// Contact detection against brute force: random polydisperse discs with walls, across many steps and
// neighbour-list rebuilds, every touching pair and every touching wall contact is a candidate.
#include <catch2/catch.hpp>
#include <set>

#include "framework/measure.hpp"
#include "framework/random.hpp"
#include "support.hpp"

using namespace rockdem;

TEST_CASE("detection: candidates include every touching pair, as brute force finds them", "[detection]") {
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e5, friction: 0.3}");
  Particles& p = sim.scene.particles;
  Random rng(11);
  const double box = 1.0;
  // A deliberately wide size range (ratio 5), so the grid's cell size is tested; starts do not overlap.
  while (p.size() < 600) {
    double r = rng.uniform(0.004, 0.02);
    Vec2 x(rng.uniform(r, box - r), rng.uniform(r, box - r));
    bool free = true;
    for (size_t j = 0; j < p.size() && free; ++j) free = (p.pos[j] - x).norm() > p.radius[j] + r;
    if (free) p.add(x, r);
  }
  assign_masses(p, Material{1000, MassModel::disc}, 1.0);
  for (auto& v : p.vel) v = Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)) * 0.2;
  sim.scene.walls = make_box(0, box, 0, box, 0.1);
  sim.scene.walls[3].velocity = Vec2(0, -0.05);  // a moving platen: wall displacement triggers rebuilds too
  sim.scene.walls[3].arc_radius = 0.8;           // and a jaw: its hollow reaches 0.27 above its chord
  sim.scene.local_damping = 0;
  sim.prepare();
  sim.begin_phase();
  size_t checked_pairs = 0, checked_walls = 0;
  for (int n = 0; n < 3000; ++n) {
    sim.step({});
    sim.detect();  // the list the next force stage will use
    if (n % 10) continue;
    std::set<std::pair<uint32_t, uint32_t>> cand;
    const PairList& pl = sim.neighbors.particle_pairs();
    for (size_t c = 0; c < pl.size(); ++c) {
      REQUIRE(pl.first[c] < pl.second[c]);
      if (c > 0) REQUIRE(std::make_pair(pl.first[c - 1], pl.second[c - 1]) < std::make_pair(pl.first[c], pl.second[c]));
      cand.insert({pl.first[c], pl.second[c]});
    }
    size_t touching = 0;
    for (uint32_t i = 0; i < p.size(); ++i)
      for (uint32_t j = i + 1; j < p.size(); ++j)
        if ((p.pos[j] - p.pos[i]).norm() < p.radius[i] + p.radius[j]) {
          ++touching;
          REQUIRE(cand.count({i, j}) == 1);
        }
    std::set<std::pair<uint32_t, uint32_t>> wcand;
    const PairList& wl = sim.neighbors.wall_pairs();
    for (size_t c = 0; c < wl.size(); ++c) wcand.insert({wl.first[c], wl.second[c]});
    size_t wall_touching = 0;
    for (uint32_t w = 0; w < sim.scene.walls.size(); ++w)
      for (uint32_t i = 0; i < p.size(); ++i) {
        const Wall& wall = sim.scene.walls[w];
        if ((closest_on_wall(wall, p.pos[i]) - p.pos[i]).norm() < p.radius[i]) {
          ++wall_touching;
          REQUIRE(wcand.count({w, i}) == 1);
        }
      }
    checked_pairs += touching;
    checked_walls += wall_touching;
    // The contact store sees the same contacts as brute force (after the next force evaluation).
  }
  INFO("rebuilds " << sim.neighbors.builds());
  CHECK(sim.neighbors.builds() > 10);
  CHECK(checked_pairs > 1000);
  CHECK(checked_walls > 50);
}
