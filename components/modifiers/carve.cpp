// `carve`: cuts a disc out of a packed specimen (the Brazilian test's specimen) by removing every particle
// that does not lie wholly inside the circle. Run it before bonding: contacts start afresh afterwards.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Carve final : public Modifier {
 public:
  Carve(std::optional<double> diameter, std::optional<Vec2> centre) : diameter_(diameter), centre_(centre) {}

  void apply(Simulation& sim) override {
    Scene& scene = sim.scene;
    Particles& p = scene.particles;
    if (!sim.events.empty()) throw ConfigError("carve: bonds have already broken; carve the specimen before loading it");
    // Default: the largest disc centred in the specimen.
    const auto [lo, hi] = specimen_bounds(scene);
    const Vec2 c = centre_ ? *centre_ : Vec2(0.5 * (lo + hi));
    const double d = diameter_ ? *diameter_ : std::min(hi.x() - lo.x(), hi.y() - lo.y());
    std::vector<uint32_t> keep;
    for (uint32_t i = 0; i < p.size(); ++i)
      if ((p.pos[i] - c).norm() + p.radius[i] <= 0.5 * d) keep.push_back(i);
    keep = whole_bodies(p, scene.clumps, keep);  // a clump is kept whole or not at all
    if (keep.empty()) throw ConfigError("carve: no particle lies inside the disc");
    const size_t before = p.size();
    remove_particles(p, scene.clumps, keep);
    // Every stored contact refers to old particle indices: they start afresh, as after a rebuild from nothing.
    sim.contacts->load(ContactStateBlock{}, false);
    sim.contacts->load(ContactStateBlock{}, true);
    sim.invalidate_neighbors();
    sim.prepare();
    std::ostringstream os;
    os << "carve: disc of diameter " << d << " m centred at (" << c.x() << ", " << c.y() << "): kept " << keep.size()
       << " of " << before << " particles";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "carve a disc"; }

 private:
  std::optional<double> diameter_;
  std::optional<Vec2> centre_;
};

}  // namespace

void register_carve(Catalog& c) {
  ParamTable t;
  t.number("diameter", units::length, "disc diameter (default: the largest disc inside the specimen)").optional().above(0);
  t.number("x", units::length, "centre x (default: the specimen's centre)").optional();
  t.number("y", units::length, "centre y (default: the specimen's centre)").optional();
  c.modifiers.add({"carve", "cuts a disc out of the specimen (removes the particles outside it)", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Modifier> {
                     if (p.has("x") != p.has("y")) p.block().fail("give both x and y of the centre, or neither");
                     std::optional<double> d;
                     std::optional<Vec2> c;
                     if (p.has("diameter")) d = p.num("diameter");
                     if (p.has("x")) c = Vec2(p.num("x"), p.num("y"));
                     return std::make_unique<Carve>(d, c);
                   }});
}

}  // namespace rockdem
