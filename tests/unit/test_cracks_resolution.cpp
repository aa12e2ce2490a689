// The crack classification does not depend on the resolution (components/analysis/CRACKS.md): the same physical
// crack, built as a disc assembly breaks it at the mean disc diameters of the Lac du Bonnet specimen at ~830,
// ~3,300 and ~13,000 discs, is named the same at each, with the report recorder's options in disc diameters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "components/analysis/cracks.hpp"
#include "components/recorders/crack_section.hpp"
#include "framework/random.hpp"

using namespace rockdem;
using namespace rockdem::analysis;

namespace {

constexpr double mm = 1e-3;

// Mean disc diameters of specimen.yaml at r_min 0.6, 0.3 and 0.15 mm: radii uniform in [r_min, 1.66 r_min], so
// d̄ = 2.66 r_min (827, 3,308 and 13,230 discs).
constexpr double diameters[] = {2.66 * 0.6 * mm, 2.66 * 0.3 * mm, 2.66 * 0.15 * mm};

Vec2 at_degrees(double d) { return Vec2(std::cos(d * std::numbers::pi / 180), std::sin(d * std::numbers::pi / 180)); }

// A crack `length` long from `from` along `direction` as an assembly of discs of diameter d breaks it: one break per
// disc along the path, each a disc from the last (sharing a disc with it), its point off the line by up to d/3.
std::vector<MicroCrack> crack_path(const Vec2& from, const Vec2& direction, double length, double d, uint64_t first_step,
                                   uint32_t first_disc, BreakMode mode, uint64_t seed) {
  Random rng(seed);
  const Vec2 across(-direction.y(), direction.x());
  std::vector<MicroCrack> out;
  const size_t count = size_t(std::lround(length / d));
  for (size_t k = 0; k < count; ++k) {
    MicroCrack m;
    m.step = first_step + k;
    m.stress = 1e6 * double(m.step);
    m.i = first_disc + uint32_t(k), m.j = first_disc + uint32_t(k) + 1;
    m.point = from + (double(k) + 0.5) * d * direction + rng.uniform(-d / 3, d / 3) * across;
    m.normal = across;
    m.mode = mode;
    m.size = d;
    out.push_back(m);
  }
  return out;
}

// The report recorder's options at mean disc diameter d, from its defaults (CrackSettings).
CrackOptions options(double d) {
  const CrackSettings s;
  return crack_options_in_diameters(d, s.link_diameters, s.tip_radius_diameters, s.touch_diameters, s.min_size);
}

// A flaw as scenarios/flaws/ cut them (2 mm aperture; single_flaw.yaml 12 mm long, double_flaw.yaml 10 mm).
Flaw flaw_at(double degrees, double length, const Vec2& centre = Vec2::Zero()) {
  Flaw f;
  f.name = "flaw";
  f.length = length, f.aperture = 2 * mm, f.angle = degrees * std::numbers::pi / 180, f.centre = centre;
  return f;
}

// A crack that leaves the round end at tip `tip` towards `direction_degrees`: from the point of the round end whose
// outward normal is nearest that direction (on the end's outer half; the corner where it meets a face otherwise),
// where the disc next to the slot breaks first.
Crack from_tip(const Flaw& f, int tip, double direction_degrees, BreakMode mode, double d) {
  const Vec2 dir = at_degrees(direction_degrees), outward = (tip == 0 ? -1.0 : 1.0) * f.direction();
  const Vec2 normal = dir.dot(outward) >= 0 ? dir : Vec2(dir - dir.dot(outward) * outward).normalized();
  const CrackReport r = analyse_cracks(crack_path(f.tip(tip) + 0.5 * f.aperture * normal, dir, 8 * mm, d, 1, 0, mode, 7), {f}, options(d));
  REQUIRE(r.cracks.size() == 1);
  return r.cracks[0];
}

}  // namespace

TEST_CASE("cracks: a crack is named the same at ~830, ~3,300 and ~13,000 discs", "[cracks]") {
  const Flaw f = flaw_at(45, 12 * mm);
  for (const double d : diameters) {
    INFO("mean disc diameter " << d / mm << " mm");
    const Crack wing = from_tip(f, 1, 90, BreakMode::tension, d);
    CHECK(wing.origin == "tip");
    CHECK(wing.origin_tip == 1);
    CHECK(wing.type == "wing");
    CHECK(from_tip(f, 1, -90, BreakMode::tension, d).type == "anti-wing");
    CHECK(from_tip(f, 0, -90, BreakMode::tension, d).type == "wing");
    CHECK(from_tip(f, 1, 50, BreakMode::shear, d).type == "coplanar secondary");
    CHECK(from_tip(f, 1, -15, BreakMode::shear, d).type == "oblique secondary");
    // A tensile crack from the middle of the upper face, growing square to it: 6 mm back from either tip, outside
    // the tip zone at every resolution (3 d̄ ≤ 4.8 mm back along the slot). Its start, the centroid of its first
    // three breaks, lies 1.5 d̄ off the face, beyond the touch distance (1 d̄): the rules name it far-field, alike
    // at every resolution (CRACKS.md, section 7, says so).
    const Vec2 up = at_degrees(90), normal = at_degrees(135), face = f.centre + 0.5 * f.aperture * normal;
    const CrackReport mid = analyse_cracks(crack_path(face, normal, 8 * mm, d, 1, 0, BreakMode::tension, 5), {f}, options(d));
    REQUIRE(mid.cracks.size() == 1);
    CHECK(mid.cracks[0].type == "far-field tensile");
    // A vertical tensile crack 8 mm beside the flaw's centre is far from it.
    const CrackReport far = analyse_cracks(crack_path(Vec2(8 * mm, -4 * mm), up, 8 * mm, d, 1, 0, BreakMode::tension, 3), {f}, options(d));
    REQUIRE(far.cracks.size() == 1);
    CHECK(far.cracks[0].type == "far-field tensile");
  }
}

TEST_CASE("cracks: two flaws bridged tip to tip coalesce alike at every resolution", "[cracks]") {
  // Two horizontal flaws with their inner tips 8 mm apart; a tensile bridge grows from both inner tips' round
  // ends and meets in the middle.
  const Flaw left = flaw_at(0, 10 * mm, Vec2(-9 * mm, 0)), right = flaw_at(0, 10 * mm, Vec2(9 * mm, 0));
  for (const double d : diameters) {
    INFO("mean disc diameter " << d / mm << " mm");
    const double gap = (right.tip(0) - left.tip(1)).norm() - left.aperture;  // between the round ends
    auto bridge = crack_path(left.tip(1) + Vec2(0.5 * left.aperture, 0), at_degrees(0), gap, d, 0, 0, BreakMode::tension, 11);
    const size_t n = bridge.size();
    for (size_t t = 0; t < n; ++t) {  // from both ends inwards
      const size_t k = t % 2 == 0 ? t / 2 : n - 1 - t / 2;
      bridge[k].step = 10 + t, bridge[k].stress = 1e6 * double(t);
    }
    std::stable_sort(bridge.begin(), bridge.end(), [](const MicroCrack& a, const MicroCrack& b) { return a.step < b.step; });
    const CrackReport r = analyse_cracks(bridge, {left, right}, options(d));
    REQUIRE(r.coalescences.size() == 1);
    CHECK(r.coalescences[0].category() == "tensile, tip-tip");
    CHECK(r.coalescences[0].step == 10 + n - 1);  // the break that closed the bridge
  }
}

TEST_CASE("crack maps: the position frames cover the whole phase evenly, whatever its length", "[cracks]") {
  Particles p;
  p.add(Vec2(0, 0), 1e-3);
  for (const size_t points : {size_t(10), size_t(256), size_t(257), size_t(5000), size_t(38100)}) {
    PositionFrames frames;
    for (size_t k = 0; k < points; ++k) {
      p.pos[0] = Vec2(double(k), 0);
      frames.add(k, p);
    }
    INFO(points << " record points, " << frames.size() << " frames");
    CHECK(frames.size() <= PositionFrames::cap + 1);
    CHECK(frames.size() >= std::min(points, PositionFrames::cap / 2));
    // Every point has a frame within 1/cap of the phase (half the spacing, which is 2/cap at most, or the latest
    // point, for the tail), and that frame holds
    // the positions of its own point.
    size_t worst = 0;
    for (size_t k = 0; k < points; ++k) {
      const PositionFrames::Frame* f = frames.nearest(k, 1);
      REQUIRE(f != nullptr);
      CHECK(double(f->xy[0]) == double(f->point));
      worst = std::max(worst, f->point > k ? f->point - k : k - f->point);
    }
    CHECK(double(worst) <= double(points) / double(PositionFrames::cap) + 1);
    CHECK(frames.nearest(0, 2) == nullptr);  // a frame of another disc count is not this scene's
  }
}
