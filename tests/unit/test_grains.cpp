// Interlocking options at installation: Voronoi grains (voronoi_grains) and pairs left unbonded
// (a bond law's unbonded_fraction, drawn by the bond installer).
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <numeric>

#include "framework/scenario.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {
Scenario grains_scenario(const std::string& extra, uint64_t seed = 1, const std::string& law = "") {
  return Scenario::build(test::yaml("seed: " + std::to_string(seed) + R"(
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 40 MPa, shear_strength: 1 MPa)" + law + R"(}
specimen: {packer: hex_lattice, columns: 40, rows: 40, radius: 1 mm}
phases:
  - name: bond
    modifiers:
      - {kind: voronoi_grains, grain_size: 10 mm}
      - {kind: bond_installer)" + extra + R"(}
    stop: {steps: 1}
)"));
}
// Both discs of a touching pair, by index.
std::vector<std::pair<size_t, size_t>> touching(const Particles& p) {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j)
      if ((p.pos[j] - p.pos[i]).norm() < p.radius[i] + p.radius[j] + 1e-9) out.push_back({i, j});
  return out;
}
size_t find(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
}  // namespace

TEST_CASE("grains: every disc in one colour, neighbouring grains apart, grains of the stated size", "[grains]") {
  auto sc = grains_scenario("");
  RunOptions opt;
  opt.quiet = true;
  sc.run(opt);
  const Particles& p = sc.simulation().scene.particles;
  // The six colour groups are the first six groups the scenario names.
  const uint64_t colours = 0x3f;
  for (size_t i = 0; i < p.size(); ++i) CHECK(std::popcount(p.groups[i] & colours) == 1);
  // Grains are the connected pieces of same-colour discs; each piece should be one Voronoi cell of the
  // 10 mm grain size: π·(10 mm)²/4 over the lattice's area per disc, 2√3·r².
  std::vector<size_t> parent(p.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (auto [i, j] : touching(p))
    if ((p.groups[i] & colours) == (p.groups[j] & colours)) parent[find(parent, i)] = find(parent, j);
  size_t pieces = 0;
  for (size_t i = 0; i < p.size(); ++i) pieces += find(parent, i) == i;
  const double discs_per_grain = M_PI * 100 / 4 / (2 * std::sqrt(3.0) * 1.0);
  const double mean = double(p.size()) / double(pieces);
  INFO(pieces << " pieces, " << mean << " discs each, a 10 mm cell holds " << discs_per_grain);
  // Colouring merges no two grains (that would double the mean); cells cut by the edge make pieces smaller.
  CHECK(mean > 0.4 * discs_per_grain);
  CHECK(mean < 1.5 * discs_per_grain);
  // The same seed gives the same grains, another seed others.
  auto again = grains_scenario("");
  again.run(opt);
  auto other = grains_scenario("", 2);
  other.run(opt);
  size_t same = 0, differ = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    same += again.simulation().scene.particles.groups[i] == p.groups[i];
    differ += other.simulation().scene.particles.groups[i] != p.groups[i];
  }
  CHECK(same == p.size());
  CHECK(differ > p.size() / 4);
}

TEST_CASE("grains: a law's unbonded_fraction leaves that share of the touching pairs unbonded", "[grains]") {
  auto sc = grains_scenario("", 1, ", unbonded_fraction: 0.3");
  RunOptions opt;
  opt.quiet = true;
  RunResult r = sc.run(opt);
  const double pairs = double(touching(sc.simulation().scene.particles).size());
  const double made = double(r.final.bonds_intact);
  // Binomial: the share bonded is 0.7 within four standard deviations.
  const double sd = std::sqrt(pairs * 0.3 * 0.7);
  INFO(made << " bonds of " << pairs << " pairs");
  CHECK(std::abs(made - 0.7 * pairs) < 4 * sd);
  CHECK(pairs > 4000);
}

TEST_CASE("grains: a within-grain block acts on the contacts inside one grain and leaves every boundary alone", "[grains]") {
  // The block is keyed on grain ids, and a colour block on the same colour: neither reaches a contact between
  // two grains (the defect of listing every colour, which every disc is in, was that it reached all of them).
  for (const char* rule : {"{within: grain, tensile_strength: 2 MPa}", "{groups: [grain_0, grain_1, grain_2, grain_3, grain_4, grain_5], tensile_strength: 2 MPa}"}) {
    Scenario sc = Scenario::build(test::yaml(std::string(R"(
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 40 MPa, shear_strength: 1 MPa}
group_contact_law: [)") + rule + R"(]
specimen: {packer: hex_lattice, columns: 40, rows: 40, radius: 1 mm}
phases:
  - name: bond
    modifiers:
      - {kind: voronoi_grains, grain_size: 10 mm}
      - {kind: bond_installer}
    stop: {steps: 1}
)"));
    RunOptions opt;
    opt.quiet = true;
    sc.run(opt);
    const Simulation& sim = sc.simulation();
    const Particles& p = sim.scene.particles;
    const ContactProbe& probe = sim.contacts->probe();
    size_t inside = 0, boundary = 0;
    for (size_t c = 0; c < probe.pair_count(); ++c) {
      const auto [i, j] = probe.pair_particles(c);
      if ((p.pos[j] - p.pos[i]).norm() > p.radius[i] + p.radius[j] + 1e-9) continue;  // not touching
      REQUIRE(p.grain[i] >= 0);
      const bool same = p.grain[i] == p.grain[j];
      INFO(rule << ": contact " << i << "–" << j << ", grains " << p.grain[i] << " and " << p.grain[j]);
      CHECK(probe.pair_parameter_set(sim.scene, c) == (same ? 1 : 0));
      (same ? inside : boundary) += 1;
    }
    CHECK(inside > 0);
    CHECK(boundary > 0);
  }
}

TEST_CASE("bond installer: an interaction range bonds exactly the pairs within γ·(r_i + r_j)", "[grains][bonds]") {
  // On the hexagonal lattice the second neighbours sit at 2√3·r = 1.73·(r_i + r_j): γ = 1.8 adds them, γ = 1.5
  // adds nothing.
  for (const double range : {1.0, 1.5, 1.8}) {
    Scenario sc = grains_scenario(", interaction_range: " + std::to_string(range));
    RunOptions opt;
    opt.quiet = true;
    sc.run(opt);
    const Simulation& sim = sc.simulation();
    const Particles& p = sim.scene.particles;
    size_t within = 0;
    for (size_t i = 0; i < p.size(); ++i)
      for (size_t j = i + 1; j < p.size(); ++j)
        within += (p.pos[j] - p.pos[i]).norm() <= std::max(range * (p.radius[i] + p.radius[j]), p.radius[i] + p.radius[j] + 1e-9);
    INFO("γ " << range);
    CHECK(sim.contacts->bond_counts().intact == within);
    CHECK(within > (range > 1.7 ? 2 * touching(p).size() - 200 : 0));
    if (range < 1.7) CHECK(within == touching(p).size());
  }
}

