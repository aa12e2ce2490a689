// `platens`: makes named walls flat platens just touching the specimen. Each becomes a straight segment across
// its inward direction through the outermost point of the discs along it, centred on the specimen's axis and
// overhanging the specimen's extent across it by a fifth on each side. A disc packed in a circle
// (circle_expansion) has the circle's halves as its walls: the flat-platen Brazilian test turns them into its
// platens this way, as the curved-jaw test turns them into jaws (`jaws`). The walls keep their names and inward
// directions, so the servo and the platen controllers move them as before.
#include <algorithm>
#include <sstream>

#include "components/modifiers/wall_reshape.hpp"
#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Platens final : public Modifier {
 public:
  Platens(std::vector<std::string> walls, ConfigNode block) : names_(std::move(walls)), block_(std::move(block)) {}

  void apply(Simulation& sim) override {
    Scene& scene = sim.scene;
    const Particles& p = scene.particles;
    if (p.size() == 0) block_.fail("platens: the specimen has no particles");
    const auto [lo, hi] = specimen_bounds(scene);
    const Vec2 c = 0.5 * (lo + hi);
    std::ostringstream os;
    os << "platens:";
    for (const std::string& name : names_) {
      Wall& w = wall_to_reshape(scene, name, block_, "platens");
      const Vec2 in = w.inward.normalized(), out = -in, across = perp(out);
      double face = -1e300, lo_across = 1e300, hi_across = -1e300;
      for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 d = p.pos[i] - c;
        face = std::max(face, d.dot(out) + p.radius[i]);
        lo_across = std::min(lo_across, d.dot(across) - p.radius[i]);
        hi_across = std::max(hi_across, d.dot(across) + p.radius[i]);
      }
      const double overhang = 0.2 * (hi_across - lo_across);
      const Vec2 on_face = c + face * out;
      reshape_wall(w, on_face + (lo_across - overhang) * across, on_face + (hi_across + overhang) * across, across, in, 0);
      os << " " << name << " at " << face << " m from (" << c.x() << ", " << c.y() << ")";
    }
    restart_wall_contacts(sim);
    sim.log.line(os.str());
  }
  std::string describe() const override { return "flat platens"; }

 private:
  std::vector<std::string> names_;
  ConfigNode block_;  // where a refusal points: the platens' block of the scenario
};

}  // namespace

void register_platens(Catalog& c) {
  ParamTable t;
  t.string_list("walls", "walls to make flat platens touching the specimen (each keeps its name and inward direction)").def_list({"top", "bottom"});
  c.modifiers.add({"platens", "makes walls flat platens just touching the specimen's outermost discs (a circle-packed Brazilian disc)", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Modifier> {
                     if (p.list("walls").empty()) p.node("walls").fail("name at least one wall");
                     return std::make_unique<Platens>(p.list("walls"), p.block());
                   }});
}

}  // namespace rockdem
