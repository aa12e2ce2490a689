// Arc walls (the Brazilian test's curved jaws): the contact geometry against hand computations, the neighbour
// list's candidates where the arc bulges past its chord, the save/load of the radius, and what the Brazilian
// report measures of the platens' contacts.
#include <catch2/catch.hpp>
#include <hdf5.h>

#include <cmath>
#include <filesystem>

#include "framework/contact_geometry.hpp"
#include "components/recorders/platen_contact.hpp"
#include "framework/neighbor.hpp"
#include "support.hpp"

using namespace rockdem;

namespace {

// The top jaw of a unit circle about the origin: the chord from (−0.8, 0.6) to (0.8, 0.6), the centre 0.6
// below it on the inward side, the arc every direction within acos(0.6) = 53.13° of +y.
Wall unit_jaw() {
  Wall w;
  w.name = "top";
  w.a = Vec2(-0.8, 0.6), w.b = Vec2(0.8, 0.6), w.inward = Vec2(0, -1);
  w.arc_radius = 1.0;
  return w;
}

struct Touch {
  bool touching;
  double overlap;
  Vec2 normal;
};

Touch touch(const Wall& w, const Vec2& x, double r) {
  Particles p;
  p.add(x, r);
  assign_masses(p, Material{1000, MassModel::disc}, 1.0);
  Vec2 n;
  ContactKinematics k;
  const bool t = detail::wall_pair_kinematics(p, w, 0, 1e-6, n, k);
  return {t, k.overlap, n};
}

}  // namespace

TEST_CASE("arc wall: overlap and normal of a disc in the hollow, near an end, beyond it and behind the jaw", "[unit][walls]") {
  const Wall w = unit_jaw();
  const ArcCircle k = arc_circle(w);
  CHECK(k.centre.norm() < 1e-15);
  CHECK(k.cos_half == Approx(0.6));
  // In the middle of the hollow: 0.1 from the arc, which bulges 0.4 above the chord there.
  Touch t = touch(w, Vec2(0, 0.9), 0.15);
  CHECK(t.touching);
  CHECK(t.overlap == Approx(0.05));
  CHECK(t.normal.x() == Approx(0).margin(1e-12));
  CHECK(t.normal.y() == Approx(1));
  // Near an end, still inside the span (45° < 53.13°): radially out from the centre.
  const double s = std::sqrt(0.5);
  t = touch(w, Vec2(0.9 * s, 0.9 * s), 0.15);
  CHECK(t.touching);
  CHECK(t.overlap == Approx(0.05));
  CHECK(t.normal.x() == Approx(s));
  CHECK(t.normal.y() == Approx(s));
  // Beyond the end (60° from +y): the contact is with the end point b = (0.8, 0.6).
  const Vec2 beyond = 0.95 * Vec2(std::sin(M_PI / 3), std::cos(M_PI / 3));
  const Vec2 to_end = Vec2(0.8, 0.6) - beyond;
  t = touch(w, beyond, 0.15);
  CHECK(t.touching);
  CHECK(t.overlap == Approx(0.15 - to_end.norm()));
  CHECK(t.normal.x() == Approx(to_end.x() / to_end.norm()));
  CHECK(t.normal.y() == Approx(to_end.y() / to_end.norm()));
  // Behind the jaw, outside its circle: pushed outward, as a segment pushes from either side.
  t = touch(w, Vec2(0, 1.1), 0.15);
  CHECK(t.touching);
  CHECK(t.overlap == Approx(0.05));
  CHECK(t.normal.y() == Approx(-1));
  // On the chord, 0.4 inside the arc: no contact, where a straight wall through a and b would touch it.
  t = touch(w, Vec2(0, 0.6), 0.15);
  CHECK_FALSE(t.touching);
  CHECK(t.overlap == Approx(-0.25));
  Wall straight = w;
  straight.arc_radius = 0;
  CHECK(touch(straight, Vec2(0, 0.6), 0.15).touching);
}

TEST_CASE("arc wall: bounds include the bulge, the face point is the middle, the polyline lies on the arc", "[unit][walls]") {
  const Wall w = unit_jaw();
  const WallBounds b = wall_bounds(w);
  CHECK(b.lo.x() == Approx(-0.8));
  CHECK(b.lo.y() == Approx(0.6));
  CHECK(b.hi.x() == Approx(0.8));
  CHECK(b.hi.y() == Approx(1.0));
  CHECK(face_point(w).y() == Approx(1.0));
  const std::vector<Vec2> line = wall_polyline(w, 8);
  REQUIRE(line.size() == 9);
  CHECK(line.front() == w.a);
  CHECK(line.back() == w.b);
  for (const Vec2& q : line) CHECK(q.norm() == Approx(1.0));
  CHECK(line[4].x() == Approx(0).margin(1e-12));  // equal angles: the middle point is the apex
  CHECK(line[4].y() == Approx(1.0));
  // A half circle (the radius is half the chord): the centre on the chord, the arc's ends bound it.
  Wall half = w;
  half.arc_radius = 0.8;
  CHECK(wall_bounds(half).hi.y() == Approx(1.4));
  for (const Vec2& q : wall_polyline(half, 8)) CHECK((q - Vec2(0, 0.6)).norm() == Approx(0.8));
}

TEST_CASE("arc wall: the neighbour list finds a disc in the bulge and leaves one on the chord, beyond the skin", "[unit][walls][detection]") {
  // Small discs so that the grid's cells are finer than the bulge (0.4): the chord's own box would miss the
  // disc at the apex, and would take the disc on the chord for a candidate.
  Particles p;
  const double r = 0.05, skin = 0.005;
  p.add(Vec2(0, 0.97), r);  // overlaps the arc's middle by 0.02
  p.add(Vec2(0, 0.62), r);  // 0.33 inside the arc, on the chord
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 16; ++j) p.add(Vec2(2 + 0.2 * i, -1 + 0.2 * j), r);  // far away: they make the grid
  NeighborList nl;
  nl.build(p, {unit_jaw()}, skin);
  const PairList& wp = nl.wall_pairs();
  REQUIRE(wp.size() == 1);
  CHECK(wp.first[0] == 0);
  CHECK(wp.second[0] == 0);
}

TEST_CASE("arc wall: the radius is saved and loaded, and a file without it loads straight walls", "[unit][walls][io]") {
  const std::string dir = test::temp_dir("arc_walls");
  std::filesystem::create_directories(dir);
  Simulation sim;
  sim.contacts = test::make_law("linear", "{kn: 1.0e5}");
  sim.scene.particles.add(Vec2(0, 0.9), 0.15);
  assign_masses(sim.scene.particles, Material{1000, MassModel::disc}, 1.0);
  sim.scene.walls = make_box(-1, 1, -1, 0.6, 0.2);
  sim.scene.walls[3] = unit_jaw();
  const std::string path = dir + "/state.h5";
  save_state(path, sim);
  const Scene loaded = test::load_saved_scene(path);
  REQUIRE(loaded.walls.size() == 4);
  CHECK(loaded.walls[3].arc_radius == 1.0);
  CHECK(loaded.walls[3].a == sim.scene.walls[3].a);
  CHECK(loaded.walls[0].arc_radius == 0);
  // The same file as an older version wrote it: no walls/arc_radius.
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    CHECK(H5Ldelete(f, "walls/arc_radius", H5P_DEFAULT) >= 0);
    H5Fclose(f);
  }
  const Scene old = test::load_saved_scene(path);
  REQUIRE(old.walls.size() == 4);
  for (const Wall& w : old.walls) CHECK(w.arc_radius == 0);
  CHECK(old.walls[3].a == sim.scene.walls[3].a);
}

TEST_CASE("platen contact: the contacts a platen carries, the arc of the disc they load and how far off the axis", "[unit][walls][report]") {
  Scene s;
  s.walls.resize(2);
  s.walls[0].name = "bottom";
  s.walls[0].a = Vec2(-1, -1), s.walls[0].b = Vec2(1, -1), s.walls[0].inward = Vec2(0, 1);
  s.walls[1] = unit_jaw();
  s.box = BoundaryBox::find(s.walls);
  // Three discs in the jaw's hollow at −10°, 0° and 10° from the axis, each 0.01 into the arc; one on the flat
  // platen 0.1 off the axis; one in the middle touching nothing.
  for (double deg : {-10.0, 0.0, 10.0}) {
    const double t = deg * M_PI / 180;
    s.particles.add(0.95 * Vec2(std::sin(t), std::cos(t)), 0.06);
  }
  s.particles.add(Vec2(0.1, -0.95), 0.06);
  s.particles.add(Vec2(0, 0), 0.06);
  s.walls[1].contacts = 3, s.walls[0].contacts = 1;  // as the contact loop counts them
  const PlatenContact c = platen_contact(s, Vec2(0, 0));
  CHECK(c.contacts == 2);
  CHECK(c.arc * 180 / M_PI == Approx(0.5 * (20 + 0)));
  CHECK(c.offset * 180 / M_PI == Approx(0.5 * (0 + std::atan(0.1) * 180 / M_PI)));
}

TEST_CASE("arc walls: the jaws refuse a wall that does not exist, naming the file, line and key", "[arc][config]") {
  const std::string dir = test::temp_dir("jaws_refusals");
  std::filesystem::create_directories(dir);
  auto scenario = [&](const std::string& name, const std::string& modifier) {
    const std::string path = dir + "/" + name + ".yaml";
    test::write_text(path, "seed: 1\ncontact_law: {name: linear, modulus: 10 GPa}\n"
                           "specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}\n"
                           "phases:\n  - name: jaws\n    modifiers: [" + modifier + "]\n    stop: {steps: 1}\n");
    return path;
  };
  const std::string missing = scenario("missing_wall", "{kind: jaws, walls: [lid]}");
  auto r = test::run_cli("run " + missing + " --quiet --out " + dir + "/run_missing");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Contains(missing + ":6") && Catch::Contains("no wall named 'lid'"));
}
