// The homogeneity measures on lattices whose contact fabric and porosity are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "components/analysis/homogeneity.hpp"
#include "framework/measure.hpp"

using namespace rockdem;
using namespace rockdem::analysis;

namespace {

struct Lattice {
  std::vector<Vec2> pos;
  std::vector<double> radius;
};

// Equal discs of radius r on rows offset by half a spacing: neighbours in the next row at ±alpha from the
// x axis touch; `spacing` is the distance between neighbours in one row (2r: touching, the hexagonal
// lattice when alpha = 60°). The whole lattice is turned by `turn`.
Lattice rows_lattice(int cols, int rows, double r, double alpha, double spacing, double turn = 0) {
  Lattice l;
  const double dx = 2 * r * std::cos(alpha), dy = 2 * r * std::sin(alpha);
  const double c = std::cos(turn), s = std::sin(turn);
  for (int k = 0; k < rows; ++k)
    for (int i = 0; i < cols; ++i) {
      const double x = i * spacing + (k % 2 ? dx : 0.0), y = k * dy;
      l.pos.push_back(Vec2(c * x - s * y, s * x + c * y));
      l.radius.push_back(r);
    }
  return l;
}

std::vector<Vec2> particle_normals(const Lattice& l, double gap = 0) {
  std::vector<Vec2> n;
  for (const DiscContact& c : find_contacts(l.pos, l.radius, {}, gap))
    if (c.j >= 0) n.push_back(c.normal);
  return n;
}

}  // namespace

TEST_CASE("fabric: the hexagonal lattice is isotropic", "[unit][analysis][fabric]") {
  const double r = 1e-3, pi = std::numbers::pi;
  const Lattice hex = rows_lattice(40, 41, r, pi / 3, 2 * r);
  const auto normals = particle_normals(hex);
  // 40 × 41 discs: 41·39 contacts in the rows and 40·(2·40 − 1) between them.
  REQUIRE(normals.size() == size_t(41 * 39 + 40 * 79));
  const Fabric f = contact_fabric(normals);
  // Three directions 60° apart in equal numbers give F = I/2 (a = 0). The lattice's edges leave 1599 contacts
  // at 0° against 1580 at each of 60° and 120°: F_xx − F_yy = (1599 − 1580)/4759, F_xy = 0, a = 2·19/4759.
  CHECK(f.fxx + f.fyy == Approx(1.0).epsilon(1e-12));
  CHECK(f.anisotropy == Approx(2.0 * 19 / 4759).epsilon(1e-9));
  CHECK(f.anisotropy < 0.01);
}

TEST_CASE("fabric: contacts only at ±α have a = 2|cos 2α| along x, and the direction turns with the lattice", "[unit][analysis][fabric]") {
  const double r = 1e-3, alpha = 40 * std::numbers::pi / 180;
  // Neighbours within a row 3.2 r apart (> 2r, and > 4r·cos α: no contact in a row); rows 2r·sin α apart, so
  // discs two rows apart are 4r·sin α = 2.57 r apart: only the ±α contacts.
  const double spacing = 4 * r * std::cos(alpha);
  for (double turn_deg : {0.0, 30.0, 90.0}) {
    const Lattice l = rows_lattice(30, 31, r, alpha, spacing, turn_deg * std::numbers::pi / 180);
    const auto normals = particle_normals(l);
    // Every disc of rows 0..29 touches two of the next row but the row ends: 30 transitions × (2·30 − 1).
    REQUIRE(normals.size() == size_t(30 * 59));
    const Fabric f = contact_fabric(normals);
    INFO("turn " << turn_deg << "°: a " << f.anisotropy << ", direction " << f.direction_deg);
    CHECK(f.anisotropy == Approx(2 * std::abs(std::cos(2 * alpha))).epsilon(1e-9));
    const double off = std::fmod(std::abs(f.direction_deg - turn_deg), 180.0);
    CHECK(std::min(off, 180 - off) < 1e-6);
  }
}

TEST_CASE("fabric: parallel chains have a = 2", "[unit][analysis][fabric]") {
  const double r = 1e-3;
  Lattice l;
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 10; ++i) {
      l.pos.push_back(Vec2(2 * r * i, 3 * r * k));
      l.radius.push_back(r);
    }
  const Fabric f = contact_fabric(particle_normals(l));
  CHECK(f.contacts == 45);
  CHECK(f.anisotropy == Approx(2.0));
  CHECK(f.direction_deg == Approx(0).margin(1e-9));
}

TEST_CASE("contacts: the gap criterion is the bond installer's, walls count, floaters and isolated discs are found", "[unit][analysis]") {
  const double r = 1e-3;
  // A row of three touching discs on a floor, one disc 0.5 r above the middle one (a gap), one far away.
  std::vector<Vec2> pos = {Vec2(r, r), Vec2(3 * r, r), Vec2(5 * r, r), Vec2(3 * r, 3.5 * r), Vec2(20 * r, 10 * r)};
  std::vector<double> rad(5, r);
  std::vector<Wall> floor(1);
  floor[0].a = Vec2(0, 0), floor[0].b = Vec2(30 * r, 0), floor[0].inward = Vec2(0, 1);
  auto counts = contact_counts(5, find_contacts(pos, rad, floor, 0));
  CHECK(counts == std::vector<int>{2, 3, 2, 0, 0});
  // With the gap tolerance of the bond installer above 0.5 r, the disc above is in contact.
  counts = contact_counts(5, find_contacts(pos, rad, floor, 0.6 * r));
  CHECK(counts == std::vector<int>{2, 4, 2, 1, 0});
  HomogeneityInput in;
  in.pos = &pos;
  in.radius = &rad;
  in.walls = floor;
  in.lo = Vec2(0, 0);
  in.hi = Vec2(30 * r, 12 * r);
  in.layers = 2;
  in.grid_columns = 2;
  in.grid_rows = 2;
  const Homogeneity h = measure_homogeneity(in);
  CHECK(h.floaters == 4);
  CHECK(h.isolated == 2);
  CHECK(h.whole.discs == 5);
  CHECK(h.whole.coordination == Approx(4.0 / 5));
  CHECK(h.layers.size() == 2);
  CHECK(h.layers[0].discs + h.layers[1].discs == 5);
  CHECK(h.grid.size() == 4);
}

TEST_CASE("porosity: discs clipped to a region, and the hexagonal lattice's 1 − π/(2√3)", "[unit][analysis]") {
  const double r = 1e-3, pi = std::numbers::pi;
  CHECK(disc_area_in_rectangle(Vec2(0, 0), r, Vec2(-1, -1), Vec2(1, 1)) == Approx(pi * r * r));
  CHECK(disc_area_in_rectangle(Vec2(0, 0), r, Vec2(0, -1), Vec2(1, 1)) == Approx(0.5 * pi * r * r).epsilon(1e-5));
  CHECK(disc_area_in_rectangle(Vec2(0, 0), r, Vec2(0, 0), Vec2(1, 1)) == Approx(0.25 * pi * r * r).epsilon(1e-5));
  // A circular segment: the part beyond x = r/2 is r²(π/3 − √3/4).
  CHECK(disc_area_in_rectangle(Vec2(0, 0), r, Vec2(0.5 * r, -1), Vec2(1, 1)) == Approx(r * r * (pi / 3 - std::sqrt(3.0) / 4)).epsilon(1e-4));
  const Lattice hex = rows_lattice(60, 60, r, pi / 3, 2 * r);
  std::vector<Vec2> pos = hex.pos;
  HomogeneityInput in;
  in.pos = &pos;
  in.radius = &hex.radius;
  // A window well inside the lattice, a whole number of cells (2r × 2√3 r) wide and tall.
  in.lo = Vec2(20 * r, 20 * std::sqrt(3.0) * r);
  in.hi = Vec2(in.lo.x() + 40 * r, in.lo.y() + 10 * std::sqrt(3.0) * r);
  in.layers = 5;
  const Homogeneity h = measure_homogeneity(in);
  CHECK(h.whole.porosity == Approx(1 - pi / (2 * std::sqrt(3.0))).epsilon(1e-3));
  for (const auto& layer : h.layers) CHECK(layer.porosity == Approx(1 - pi / (2 * std::sqrt(3.0))).epsilon(2e-3));
  CHECK(h.layer_porosity.max - h.layer_porosity.min < 1e-3);
}
