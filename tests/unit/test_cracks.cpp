// Cracks, coalescence and fragments (components/analysis/cracks.hpp) on constructed break logs whose answers
// follow from the rules in components/analysis/CRACKS.md.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

#include "components/analysis/cracks.hpp"
#include "framework/random.hpp"

using namespace rockdem;
using namespace rockdem::analysis;

namespace {

constexpr double mm = 1e-3;

Vec2 at_degrees(double d) { return Vec2(std::cos(d * std::numbers::pi / 180), std::sin(d * std::numbers::pi / 180)); }

// `count` breaks from `from` along `direction`, `spacing` apart and as wide, each sharing a disc with the next
// (bonds first_disc–first_disc+1, first_disc+1–first_disc+2, …), one per step from first_step.
std::vector<MicroCrack> chain(const Vec2& from, const Vec2& direction, size_t count, double spacing, uint64_t first_step,
                              uint32_t first_disc, BreakMode mode = BreakMode::tension) {
  std::vector<MicroCrack> out;
  for (size_t k = 0; k < count; ++k) {
    MicroCrack m;
    m.step = first_step + k;
    m.stress = 1e6 * double(m.step);
    m.i = first_disc + uint32_t(k), m.j = first_disc + uint32_t(k) + 1;
    m.point = from + double(k) * spacing * direction;
    m.normal = Vec2(direction.y(), -direction.x());  // the bond broke across the crack: perp(normal) = direction
    m.mode = mode;
    m.size = spacing;
    out.push_back(m);
  }
  return out;
}

// The breaks of several chains as one log, in time order.
std::vector<MicroCrack> in_time_order(const std::vector<std::vector<MicroCrack>>& chains) {
  std::vector<MicroCrack> all;
  for (const auto& c : chains) all.insert(all.end(), c.begin(), c.end());
  std::stable_sort(all.begin(), all.end(), [](const MicroCrack& a, const MicroCrack& b) { return a.step < b.step; });
  return all;
}

// A flaw 10 mm long, 1 mm wide, at 45°, centred at the origin: its upper tip (tip 1) is at (3.54, 3.54) mm.
Flaw inclined_flaw(double degrees = 45) {
  Flaw f;
  f.name = "flaw";
  f.length = 10 * mm, f.aperture = 1 * mm, f.angle = degrees * std::numbers::pi / 180;
  return f;
}

CrackOptions flaw_options() {
  CrackOptions o;
  o.tip_radius = 1 * mm;
  o.touch_distance = 0.5 * mm;
  return o;
}

// One crack of 10 breaks from `from` along `direction`, 0.5 mm apart, the first 0.2 mm out.
Crack single_crack(const Flaw& flaw, const Vec2& from, const Vec2& direction, BreakMode mode) {
  const CrackReport r = analyse_cracks(chain(from + 0.2 * mm * direction, direction, 10, 0.5 * mm, 1, 0, mode), {flaw}, flaw_options());
  REQUIRE(r.cracks.size() == 1);
  return r.cracks[0];
}

}  // namespace

TEST_CASE("cracks: tension and rolling open; shear and combined open only under a net tension; compression never", "[cracks]") {
  auto broke = [](BreakMode mode, double normal_force) {
    MicroCrack m;
    m.mode = mode;
    m.normal_force = normal_force;
    return is_tensile(m);
  };
  for (double fn : {-1.0, 1.0}) {
    CHECK(broke(BreakMode::tension, fn));
    CHECK(broke(BreakMode::rolling, fn));
    CHECK_FALSE(broke(BreakMode::compression, fn));
  }
  CHECK(broke(BreakMode::shear, -1.0));
  CHECK(broke(BreakMode::combined, -1.0));
  CHECK_FALSE(broke(BreakMode::shear, 1.0));
  CHECK_FALSE(broke(BreakMode::combined, 1.0));
  CHECK_FALSE(broke(BreakMode::shear, 0.0));
}

TEST_CASE("cracks: two straight chains are two cracks of known length and orientation, ids by start step", "[cracks]") {
  // A vertical crack from step 100, one at 30° from step 50, and a pair of breaks: too few for a macro-crack.
  const auto vertical = chain(Vec2(0, 0), at_degrees(90), 10, 1 * mm, 100, 0);
  const auto inclined = chain(Vec2(20 * mm, 0), at_degrees(30), 10, 1 * mm, 50, 100, BreakMode::shear);
  const auto pair = chain(Vec2(-20 * mm, 0), at_degrees(0), 2, 1 * mm, 75, 200);
  const auto micro = in_time_order({vertical, inclined, pair});
  const CrackReport r = analyse_cracks(micro, {}, CrackOptions{});
  REQUIRE(r.cracks.size() == 2);
  CHECK(r.clusters == 1);
  const Crack& first = r.cracks[0];
  const Crack& second = r.cracks[1];
  CHECK(first.id == 1);
  CHECK(second.id == 2);
  CHECK(first.start_step == 50);
  CHECK(first.start_stress == Approx(50e6));
  CHECK(second.start_step == 100);
  CHECK(first.orientation == Approx(30).margin(1));
  CHECK(second.orientation == Approx(90).margin(1));
  CHECK(first.angle_to_loading == Approx(60).margin(1));
  CHECK(second.angle_to_loading == Approx(0).margin(1));
  // Nine spacings long; the path runs between the centroids of the end bins (2 mm, two breaks each), so it
  // may be short by up to a bin.
  CHECK(first.length == Approx(9 * mm).margin(2 * mm));
  CHECK(second.length == Approx(9 * mm).margin(2 * mm));
  CHECK(first.path.size() >= 4);
  // The centroid of the first three breaks: 1 mm up the vertical crack.
  CHECK((second.start_point - Vec2(0, 1 * mm)).norm() < 1e-12);
  REQUIRE(second.members.size() == 10);
  CHECK(std::is_sorted(second.members.begin(), second.members.end()));
  for (size_t k = 0; k < micro.size(); ++k) {
    const int expected = micro[k].i >= 200 ? 0 : micro[k].i >= 100 ? 1 : 2;
    CHECK(r.crack_of[k] == expected);
  }
  CHECK(first.origin == "far-field");
  CHECK(first.type == "far-field shear");
  CHECK(second.type == "far-field tensile");
}

TEST_CASE("cracks: a crack within one bin is the span of its points, and never shorter than a break", "[cracks]") {
  // Five breaks 0.1 mm apart but 0.3 mm wide: span 0.4 mm, one bin of 0.6 mm.
  auto micro = chain(Vec2(1 * mm, 1 * mm), at_degrees(0), 5, 0.1 * mm, 1, 0);
  for (auto& m : micro) m.size = 0.3 * mm;
  Crack c = analyse_cracks(micro, {}, CrackOptions{}).cracks.at(0);
  REQUIRE(c.path.size() == 2);
  const Vec2 a = c.path[0].x() < c.path[1].x() ? c.path[0] : c.path[1], b = c.path[0].x() < c.path[1].x() ? c.path[1] : c.path[0];
  CHECK((a - Vec2(1 * mm, 1 * mm)).norm() < 1e-12);
  CHECK((b - Vec2(1.4 * mm, 1 * mm)).norm() < 1e-12);
  CHECK(c.length == Approx(0.4 * mm));
  for (auto& m : micro) m.size = 1 * mm;
  c = analyse_cracks(micro, {}, CrackOptions{}).cracks.at(0);
  CHECK(c.length == Approx(1 * mm));
}

TEST_CASE("cracks: breaks at one point take the axis of their bonds, averaged as axes", "[cracks]") {
  // Five breaks of one disc at one point along 10°, two of them with the normal reversed (190°): an average
  // of angles would give 100° or so, the doubled-angle average 10°.
  std::vector<MicroCrack> micro;
  for (uint32_t k = 0; k < 5; ++k) {
    MicroCrack m;
    m.step = k, m.i = 0, m.j = k + 1;
    m.point = Vec2(2 * mm, 3 * mm);
    const Vec2 along = at_degrees(k % 2 ? 190 : 10);
    m.normal = Vec2(along.y(), -along.x());
    m.mode = BreakMode::tension, m.size = 0.5 * mm;
    micro.push_back(m);
  }
  const Crack c = analyse_cracks(micro, {}, CrackOptions{}).cracks.at(0);
  CHECK(c.orientation == Approx(10).margin(1e-6));
  CHECK(c.length == Approx(0.5 * mm));
}

TEST_CASE("cracks: chains without a disc in common link when closer than the link distance", "[cracks]") {
  // Two vertical chains 1.5 mm apart, about the origin (negative cells too), on separate discs.
  const auto left = chain(Vec2(-0.75 * mm, -2 * mm), at_degrees(90), 5, 1 * mm, 1, 0);
  const auto right = chain(Vec2(0.75 * mm, -2 * mm), at_degrees(90), 5, 1 * mm, 10, 100);
  const auto micro = in_time_order({left, right});
  CrackOptions o;
  CHECK(analyse_cracks(micro, {}, o).cracks.size() == 2);
  o.link_distance = 1 * mm;
  CHECK(analyse_cracks(micro, {}, o).cracks.size() == 2);
  o.link_distance = 2 * mm;
  const CrackReport r = analyse_cracks(micro, {}, o);
  REQUIRE(r.cracks.size() == 1);
  CHECK(r.cracks[0].members.size() == 10);
}

TEST_CASE("cracks: the grid links exactly the pairs a search of every pair links", "[cracks]") {
  Random rng(7);
  std::vector<MicroCrack> micro(400);
  for (size_t k = 0; k < micro.size(); ++k) {
    micro[k].step = k;
    micro[k].i = uint32_t(2 * k), micro[k].j = uint32_t(2 * k + 1);  // no disc shared: distance only
    micro[k].point = Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10)) * mm;
    micro[k].mode = BreakMode::tension, micro[k].size = 0.1 * mm;
  }
  CrackOptions o;
  o.link_distance = 0.7 * mm;
  o.min_size = 1;
  const CrackReport r = analyse_cracks(micro, {}, o);
  std::vector<size_t> parent(micro.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t a = 0; a < micro.size(); ++a)
    for (size_t b = a + 1; b < micro.size(); ++b)
      if ((micro[a].point - micro[b].point).norm() < o.link_distance) parent[root(a)] = root(b);
  size_t components = 0, mismatches = 0;
  for (size_t a = 0; a < micro.size(); ++a) {
    components += root(a) == a;
    for (size_t b = a + 1; b < micro.size(); ++b) mismatches += (root(a) == root(b)) != (r.crack_of[a] == r.crack_of[b]);
  }
  CHECK(mismatches == 0);
  CHECK(r.cracks.size() == components);
  CHECK(components > 20);  // neither all apart nor all one
  CHECK(components < 350);
}

TEST_CASE("cracks: mode by shares, and for a mixed crack which kind came first", "[cracks]") {
  auto modes = [](std::vector<BreakMode> m) {
    auto micro = chain(Vec2(0, 0), at_degrees(90), m.size(), 1 * mm, 1, 0);
    for (size_t k = 0; k < m.size(); ++k) micro[k].mode = m[k];
    return analyse_cracks(micro, {}, CrackOptions{}).cracks.at(0);
  };
  using enum BreakMode;
  const Crack tensile = modes({tension, rolling, tension, tension, shear, tension, tension, tension, combined, tension});
  CHECK(tensile.tensile_share == Approx(0.8));
  CHECK(tensile.shear_share == Approx(0.2));
  CHECK(tensile.mode == "tensile");
  CHECK(modes({shear, compression, combined, shear, shear, shear, tension}).mode == "shear");
  const Crack tensile_first = modes({tension, tension, shear, rolling, tension, shear, compression, shear});
  CHECK(tensile_first.tensile_share == Approx(0.5));
  CHECK(tensile_first.mode == "tensile-shear");
  CHECK(modes({shear, combined, tension, shear, rolling, tension, tension, shear}).mode == "shear-tensile");
}

TEST_CASE("cracks: Flaw direction, tips and distance to the slot", "[cracks]") {
  Flaw f;
  f.centre = Vec2(1, 2), f.length = 4, f.aperture = 0.5, f.angle = 30 * std::numbers::pi / 180;
  const Vec2 d = at_degrees(30), n = at_degrees(120);
  CHECK((f.direction() - d).norm() < 1e-15);
  CHECK((f.tip(0) - (f.centre - 2 * d)).norm() < 1e-14);
  CHECK((f.tip(1) - (f.centre + 2 * d)).norm() < 1e-14);
  CHECK(f.distance(f.centre) == 0);
  CHECK(f.distance(f.centre + 1.5 * d + 0.2 * n) == 0);  // inside the slot
  CHECK(f.distance(f.centre + 0.5 * d + 1.0 * n) == Approx(0.75));  // beside it: 1 from the line, less the half aperture
  CHECK(f.distance(f.centre - 1.9 * d - 1.0 * n) == Approx(0.75));
  CHECK(f.distance(f.tip(1) + 2.0 * d) == Approx(1.75));  // beyond a tip, along the line
  CHECK(f.distance(f.tip(0) - 0.6 * d + 0.8 * n) == Approx(0.75));  // beyond a tip, round its end
}

TEST_CASE("cracks: where a crack started, at a flaw's tip, on its face or away from it", "[cracks]") {
  const Flaw flaw = inclined_flaw();
  const Crack at_tip = single_crack(flaw, flaw.tip(1), at_degrees(90), BreakMode::tension);
  CHECK(at_tip.origin == "tip");
  CHECK(at_tip.origin_flaw == 0);
  CHECK(at_tip.origin_tip == 1);
  CHECK(at_tip.flaws_touched == std::vector<int>{0});
  // From the middle of the face, square to it: the first break is inside the slot.
  const Crack on_face = single_crack(flaw, flaw.centre + 0.1 * mm * at_degrees(135), at_degrees(135), BreakMode::shear);
  CHECK(on_face.origin == "face");
  CHECK(on_face.origin_flaw == 0);
  CHECK(on_face.origin_tip == -1);
  CHECK(on_face.type == "face shear");
  CHECK(on_face.flaws_touched == std::vector<int>{0});
  const Crack away = single_crack(flaw, Vec2(20 * mm, 0), at_degrees(90), BreakMode::tension);
  CHECK(away.origin == "far-field");
  CHECK(away.origin_flaw == -1);
  CHECK(away.flaws_touched.empty());
  CHECK(away.type == "far-field tensile");
}

TEST_CASE("cracks: from a flaw's upper tip, a tensile crack growing up is a wing, one growing down an anti-wing", "[cracks]") {
  const Flaw flaw = inclined_flaw();
  const Crack up = single_crack(flaw, flaw.tip(1), at_degrees(90), BreakMode::tension);
  CHECK(up.mode == "tensile");
  CHECK(up.type == "wing");
  const Crack down = single_crack(flaw, flaw.tip(1), at_degrees(-90), BreakMode::tension);
  CHECK(down.origin == "tip");
  CHECK(down.origin_tip == 1);
  CHECK(down.type == "anti-wing");
  // The lower tip mirrors it: down is the wing.
  CHECK(single_crack(flaw, flaw.tip(0), at_degrees(-90), BreakMode::tension).type == "wing");
  CHECK(single_crack(flaw, flaw.tip(0), at_degrees(90), BreakMode::tension).type == "anti-wing");
  // A flaw square to σ1 has no upper tip: a tensile crack from its tip is a wing either way.
  const Flaw flat = inclined_flaw(3);
  CHECK(single_crack(flat, flat.tip(1), at_degrees(-90), BreakMode::tension).type == "wing");
  const Flaw steeper = inclined_flaw(8);
  CHECK(single_crack(steeper, steeper.tip(1), at_degrees(-90), BreakMode::tension).type == "anti-wing");
}

TEST_CASE("cracks: a shear crack from a tip along the flaw is coplanar, across it oblique, by its early direction", "[cracks]") {
  const Flaw flaw = inclined_flaw();
  const Crack along = single_crack(flaw, flaw.tip(1), at_degrees(45 + 10), BreakMode::shear);
  CHECK(along.origin == "tip");
  CHECK(along.type == "coplanar secondary");
  const Crack across = single_crack(flaw, flaw.tip(1), at_degrees(45 - 60), BreakMode::shear);
  CHECK(across.type == "oblique secondary");
  // Mixed counts as shear here.
  auto mixed = chain(flaw.tip(1) + 0.2 * mm * at_degrees(-15), at_degrees(-15), 10, 0.5 * mm, 1, 0, BreakMode::shear);
  for (size_t k = 0; k < 5; ++k) mixed[2 * k].mode = BreakMode::tension;
  const Crack oblique_mixed = analyse_cracks(mixed, {flaw}, flaw_options()).cracks.at(0);
  CHECK(oblique_mixed.mode == "tensile-shear");
  CHECK(oblique_mixed.type == "oblique secondary");
  // Three breaks along the flaw, then seven that turn square to it: the crack's axis leans away from the
  // flaw, but it left the tip along it.
  auto early = chain(flaw.tip(1) + 0.2 * mm * at_degrees(45), at_degrees(45), 3, 0.5 * mm, 1, 0, BreakMode::shear);
  const auto turned = chain(early.back().point + 0.5 * mm * at_degrees(135), at_degrees(135), 7, 0.5 * mm, 4, 3, BreakMode::shear);
  early.insert(early.end(), turned.begin(), turned.end());
  const Crack bent = analyse_cracks(early, {flaw}, flaw_options()).cracks.at(0);
  REQUIRE(bent.members.size() == 10);
  CHECK(std::abs(bent.orientation - 45) > 15);
  CHECK(bent.type == "coplanar secondary");
}

TEST_CASE("cracks: flaws coalesce at the break that joins them, tip to tip", "[cracks]") {
  // Two horizontal flaws, inner tips at x = ±2 mm; a tensile bridge of ten breaks grows from both tips and
  // meets in the middle; later a wing grows from the left flaw's outer tip.
  Flaw left = inclined_flaw(0), right = inclined_flaw(0);
  left.length = right.length = 8 * mm, left.aperture = right.aperture = 0.5 * mm;
  left.centre = Vec2(-6 * mm, 0), right.centre = Vec2(6 * mm, 0);
  auto bridge = chain(Vec2(-1.8 * mm, 0), at_degrees(0), 10, 0.4 * mm, 0, 0);
  const std::vector<size_t> growth{0, 9, 1, 8, 2, 7, 3, 6, 4, 5};  // from both ends; break 5 closes the gap
  for (size_t t = 0; t < growth.size(); ++t) bridge[growth[t]].step = 10 + t, bridge[growth[t]].stress = 1e6 * double(t);
  const auto wing = chain(left.tip(0) + Vec2(0, 0.2 * mm), at_degrees(90), 6, 0.5 * mm, 30, 100);
  const auto micro = in_time_order({bridge, wing});
  const CrackReport r = analyse_cracks(micro, {left, right}, flaw_options());
  REQUIRE(r.cracks.size() == 2);
  CHECK(r.cracks[0].flaws_touched == std::vector<int>{0, 1});
  REQUIRE(r.coalescences.size() == 1);
  const Coalescence& c = r.coalescences[0];
  CHECK(c.flaw_a == 0);
  CHECK(c.flaw_b == 1);
  CHECK(c.step == 19);
  CHECK(c.stress == Approx(9e6));
  CHECK(c.crack == 1);
  CHECK(c.mode == "tensile");
  CHECK(c.geometry == "tip-tip");
  CHECK(c.category() == "tensile, tip-tip");
  // The wing alone touches one flaw: nothing coalesces.
  CHECK(analyse_cracks(wing, {left, right}, flaw_options()).coalescences.empty());
}

TEST_CASE("cracks: a chain from a tip to the face of another flaw coalesces them tip-face", "[cracks]") {
  // A vertical flaw 4 mm to the right of the left flaw's inner tip, its tips 4 mm above and below the chain.
  Flaw left = inclined_flaw(0), upright = inclined_flaw(90);
  left.length = upright.length = 8 * mm, left.aperture = upright.aperture = 0.5 * mm;
  left.centre = Vec2(-6 * mm, 0), upright.centre = Vec2(4 * mm, 0);
  auto micro = chain(Vec2(-1.8 * mm, 0), at_degrees(0), 15, 0.4 * mm, 1, 0, BreakMode::shear);
  for (size_t k = 0; k < micro.size(); k += 2) micro[k].mode = BreakMode::tension;
  for (const auto& flaws : {std::vector<Flaw>{left, upright}, std::vector<Flaw>{upright, left}}) {
    const CrackReport r = analyse_cracks(micro, flaws, flaw_options());
    REQUIRE(r.coalescences.size() == 1);
    CHECK(r.coalescences[0].flaw_a == 0);
    CHECK(r.coalescences[0].flaw_b == 1);
    CHECK(r.coalescences[0].step == 14);  // the break 0.6 mm from the upright's line is within touch of its slot
    CHECK(r.coalescences[0].geometry == "tip-face");
    CHECK(r.coalescences[0].mode == "mixed");
  }
}

TEST_CASE("cracks: sets join through a flaw for coalescence, macro-cracks do not", "[cracks]") {
  // Three flaws in a row; the first bridge joins 0 and 1, the second 1 and 2, so 0 and 2 join with it.
  std::vector<Flaw> flaws(3, inclined_flaw(0));
  for (size_t f = 0; f < 3; ++f) flaws[f].length = 8 * mm, flaws[f].aperture = 0.5 * mm, flaws[f].centre = Vec2(12 * mm * double(f), 0);
  const auto first = chain(flaws[0].tip(1) + Vec2(0.2 * mm, 0), at_degrees(0), 10, 0.4 * mm, 1, 0, BreakMode::shear);
  const auto second = chain(flaws[1].tip(1) + Vec2(0.2 * mm, 0), at_degrees(0), 10, 0.4 * mm, 20, 100);
  const CrackReport r = analyse_cracks(in_time_order({first, second}), flaws, flaw_options());
  REQUIRE(r.cracks.size() == 2);
  REQUIRE(r.coalescences.size() == 3);
  CHECK(r.coalescences[0].flaw_a == 0);
  CHECK(r.coalescences[0].flaw_b == 1);
  CHECK(r.coalescences[0].step == 9);  // the ninth break, 0.6 mm from the tip, touches flaw 1's slot
  CHECK(r.coalescences[0].crack == 1);
  CHECK(r.coalescences[0].mode == "shear");
  for (size_t k = 1; k < 3; ++k) {
    CHECK(r.coalescences[k].step == 28);
    CHECK(r.coalescences[k].crack == 2);
    CHECK(r.coalescences[k].mode == "mixed");  // ten shear breaks and nine tensile in the joined set
    CHECK(r.coalescences[k].geometry == "tip-tip");
  }
  CHECK(r.coalescences[1].flaw_a == 0);
  CHECK(r.coalescences[1].flaw_b == 2);
  CHECK(r.coalescences[2].flaw_a == 1);
  CHECK(r.coalescences[2].flaw_b == 2);
}

TEST_CASE("cracks: the input must be a break log in time order", "[cracks]") {
  auto micro = chain(Vec2(0, 0), at_degrees(0), 5, 1 * mm, 1, 0);
  std::swap(micro[1], micro[3]);
  CHECK_THROWS_AS(analyse_cracks(micro, {}, CrackOptions{}), std::invalid_argument);
  CHECK(analyse_cracks({}, {}, CrackOptions{}).cracks.empty());
}

TEST_CASE("cracks: fragments are the pieces of the intact-bond graph, largest area first", "[cracks]") {
  // {0, 1, 2} of area 3, {3, 4} of area 2, {5, 6} of area 4, and disc 7 alone of area 2 (ties: lowest disc first).
  const std::vector<std::pair<uint32_t, uint32_t>> bonds{{0, 1}, {2, 1}, {3, 4}, {5, 6}, {1, 0}};
  const std::vector<double> area{1, 1, 1, 1, 1, 2, 2, 2};
  const std::vector<Fragment> f = fragments(8, bonds, area);
  REQUIRE(f.size() == 4);
  CHECK(f[0].discs == 2);
  CHECK(f[0].area == 4);
  CHECK(f[1].discs == 3);
  CHECK(f[1].area == 3);
  CHECK(f[2].discs == 2);
  CHECK(f[2].area == 2);
  CHECK(f[3].discs == 1);
  CHECK(f[3].area == 2);
  CHECK(fragments(0, {}, {}).empty());
  CHECK_THROWS_AS(fragments(3, {{0, 3}}, {1, 1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(fragments(3, {}, {1, 1}), std::invalid_argument);
}
