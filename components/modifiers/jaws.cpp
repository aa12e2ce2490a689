// `jaws`: the ISRM suggested method's curved jaws for the Brazilian test (ISRM 1978, "Suggested methods for
// determining tensile strength of rock materials", Int. J. Rock Mech. Min. Sci. 15:99–103). Each named wall
// (the flat platens by default) becomes a concave arc of radius radius_ratio × the specimen's radius, its
// hollow toward the specimen, centred on the specimen's axis along the wall's inward direction and just touching
// the outermost disc, as the flat platen did. The load then spreads over an arc of the disc instead of one or
// two discs at the pole. The walls keep their names and inward directions, so the servo and the platen
// controllers move them as before.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "components/modifiers/wall_reshape.hpp"
#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Jaws final : public Modifier {
 public:
  Jaws(std::vector<std::string> walls, double radius_ratio, double chord_ratio, ConfigNode block)
      : names_(std::move(walls)), radius_ratio_(radius_ratio), chord_ratio_(chord_ratio), block_(std::move(block)) {}

  void apply(Simulation& sim) override {
    Scene& scene = sim.scene;
    const Particles& p = scene.particles;
    if (p.size() == 0) block_.fail("jaws: the specimen has no particles");
    // The specimen: the centre of its extent (as carve's), the radius that reaches the farthest rim from it, so
    // that the jaw's circle holds every disc.
    const auto [lo, hi] = specimen_bounds(scene);
    const Vec2 c = 0.5 * (lo + hi);
    double radius = 0;
    for (size_t i = 0; i < p.size(); ++i) radius = std::max(radius, (p.pos[i] - c).norm() + p.radius[i]);
    const double jaw = radius_ratio_ * radius, half_chord = chord_ratio_ * radius;
    for (const std::string& name : names_) {
      Wall& w = wall_to_reshape(scene, name, block_, "jaws");
      const Vec2 in = w.inward.normalized(), out = -in, across = perp(out);
      // The jaw's middle (its apex) goes where the jaw, coming in along the axis, first meets a disc: disc i
      // touches the jaw's circle from inside when the apex is at y − √((R − r)² − x²) + R (x, y: the disc's
      // centre across and along the axis from the specimen's centre).
      double apex = -1e300;
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 d = p.pos[i] - c;
        const double x = d.dot(across), inside = jaw - p.radius[i];
        apex = std::max(apex, d.dot(out) - std::sqrt(std::max(0.0, inside * inside - x * x)) + jaw);
      }
      const Vec2 centre = c + (apex - jaw) * out;
      const Vec2 mid_chord = centre + std::sqrt(jaw * jaw - half_chord * half_chord) * out;
      reshape_wall(w, mid_chord - half_chord * across, mid_chord + half_chord * across, across, in, jaw);
      check_clear(p, w, block_);
    }
    restart_wall_contacts(sim);
    std::ostringstream os;
    os << "jaws: ";
    for (const auto& n : names_) os << n << " ";
    os << "now arcs of radius " << jaw << " m (" << radius_ratio_ << " × the specimen's radius " << radius << " m about ("
       << c.x() << ", " << c.y() << ")), chord " << 2 * half_chord << " m";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "curved jaws"; }

 private:
  // A jaw placed on a specimen that is far from a disc could reach past its first contact with an end.
  static void check_clear(const Particles& p, const Wall& w, const ConfigNode& block) {
    for (size_t i = 0; i < p.size(); ++i)
      if ((closest_on_wall(w, p.pos[i]) - p.pos[i]).norm() < p.radius[i] * (1 - 1e-9))
        block.fail("jaws: wall '" + w.name + "' as a jaw would overlap particle " + std::to_string(i) +
                          ": the specimen is not a disc its jaws can touch at the pole (carve it first)");
  }

  std::vector<std::string> names_;
  double radius_ratio_, chord_ratio_;
  ConfigNode block_;  // where a refusal points: the jaws' block of the scenario
};

}  // namespace

void register_jaws(Catalog& c) {
  ParamTable t;
  t.string_list("walls", "walls to replace by jaws (each keeps its name and inward direction)").def_list({"top", "bottom"});
  t.number("radius_ratio", units::none, "the jaw's radius over the specimen's (the farthest rim from the centre of the discs' extent); ISRM: 1.5").def(1.5).min(1);
  t.number("chord_ratio", units::none,
           "the distance between the jaw's ends over the specimen's diameter (0.8: the ends 46° from the pole on a disc with radius_ratio 1.5, far beyond the loaded arc); at most radius_ratio")
      .def(0.8)
      .above(0);
  c.modifiers.add({"jaws", "replaces the platens by the ISRM's curved jaws (arcs of 1.5 × the disc's radius) for the Brazilian test", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Modifier> {
                     if (p.num("chord_ratio") > p.num("radius_ratio")) {
                       std::ostringstream os;
                       os << "the chord is longer than the jaw's diameter: at most radius_ratio (" << p.num("radius_ratio") << ")";
                       p.node("chord_ratio").fail(os.str());
                     }
                     if (p.list("walls").empty()) p.node("walls").fail("name at least one wall");
                     return std::make_unique<Jaws>(p.list("walls"), p.num("radius_ratio"), p.num("chord_ratio"), p.block());
                   }});
}

}  // namespace rockdem
