// `flaw`: a pre-existing flaw in the specimen. Open: a slot of the given length and aperture (round ends, as
// a water-jet cut leaves) whose discs are removed. Closed: the discs stay; the contacts across the flaw's line
// are never bonded, and a `group_contact_law` block with `flaws: [name]` gives them their own friction. Several
// flaws per specimen, each its own modifier; each one's geometry relative to those cut before it (ligament
// between the inner tips, bridging angle, overlap and spacing) is logged. Cut flaws before the bond installer.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class FlawCutter final : public Modifier {
 public:
  FlawCutter(Flaw flaw, Vec2 offset, ConfigNode block) : flaw_(std::move(flaw)), offset_(offset), block_(std::move(block)) {}

  void apply(Simulation& sim) override {
    Scene& scene = sim.scene;
    if (sim.contacts->bond_counts().intact > 0 || !sim.events.empty())
      block_.fail("flaw " + flaw_.name + ": the specimen is already bonded; put the flaw before the bond_installer");
    const Bounds b = specimen_bounds(scene);
    Flaw f = flaw_;
    f.centre = 0.5 * (b.lo + b.hi) + offset_;
    if (!inside(f, b)) {
      // Blame the offset when the same flaw would fit at the centre, else its length.
      Flaw centred = f;
      centred.centre = 0.5 * (b.lo + b.hi);
      const char* key = !inside(centred, b) ? "length" : std::abs(offset_.x()) >= std::abs(offset_.y()) ? "offset_x" : "offset_y";
      std::ostringstream os;
      os << "flaw " << f.name << " reaches outside the specimen (" << b.lo.x() << " … " << b.hi.x() << " m by " << b.lo.y()
         << " … " << b.hi.y() << " m): tips at (" << f.tip(0).x() << ", " << f.tip(0).y() << ") and (" << f.tip(1).x()
         << ", " << f.tip(1).y() << ") m";
      block_.child(key).fail(os.str());
    }
    for (const Flaw& g : scene.flaws) {
      if (g.name == f.name) block_.child("name").fail("a second flaw named " + f.name + "; give each flaw its own name");
      const double gap = segment_distance(f, g) - 0.5 * (f.aperture + g.aperture);
      if (gap <= 0) block_.fail("flaw " + f.name + " overlaps flaw " + g.name + " (flaws must not touch)");
    }
    std::ostringstream os;
    os.precision(4);
    os << "flaw " << f.name << ": " << (f.closed ? "closed" : "open") << ", length " << f.length << " m, aperture "
       << f.aperture << " m, at " << f.angle * 180 / std::numbers::pi << " deg, centre (" << f.centre.x() << ", "
       << f.centre.y() << ") m";
    if (!f.closed) {
      Particles& p = scene.particles;
      std::vector<uint32_t> keep;
      for (uint32_t i = 0; i < p.size(); ++i)
        if (f.distance_to_line(p.pos[i]) >= 0.5 * f.aperture) keep.push_back(i);
      // A clump goes whole: a slot that reaches one of its members takes the body.
      keep = whole_bodies(p, scene.clumps, keep);
      const size_t removed = p.size() - keep.size();
      if (removed == 0) block_.child("aperture").fail("flaw " + f.name + ": the slot holds no disc centre; widen the aperture");
      remove_particles(p, scene.clumps, keep);
      // Stored contacts refer to old particle indices; nothing is bonded yet, so they start afresh.
      sim.contacts->load(ContactStateBlock{}, false);
      sim.contacts->load(ContactStateBlock{}, true);
      sim.invalidate_neighbors();
      os << ": removed " << removed << " discs";
    }
    for (const Flaw& g : scene.flaws) {
      const FlawPairGeometry pg = flaw_pair_geometry(g, f);
      os << "; from " << g.name << ": ligament " << pg.ligament << " m, bridging angle " << pg.bridging_angle
         << " deg, horizontal overlap " << pg.overlap << " m, vertical spacing " << pg.spacing << " m";
    }
    scene.flaws.push_back(f);
    ++scene.groups_version;  // the contacts across a closed flaw take its parameters
    sim.prepare();
    sim.log.line(os.str());
  }
  std::string describe() const override { return "flaw " + flaw_.name; }

 private:
  static bool inside(const Flaw& f, const Bounds& b) {
    const double r = 0.5 * f.aperture;
    for (int k = 0; k < 2; ++k) {
      const Vec2 t = f.tip(k);
      if (t.x() - r < b.lo.x() || t.x() + r > b.hi.x() || t.y() - r < b.lo.y() || t.y() + r > b.hi.y()) return false;
    }
    return true;
  }
  // Shortest distance between the two flaws' lines (0 when they cross).
  static double segment_distance(const Flaw& a, const Flaw& b) {
    if (a.crosses(b.tip(0), b.tip(1))) return 0;
    return std::min({a.distance_to_line(b.tip(0)), a.distance_to_line(b.tip(1)), b.distance_to_line(a.tip(0)),
                     b.distance_to_line(a.tip(1))});
  }

  Flaw flaw_;
  Vec2 offset_;
  ConfigNode block_;
};

}  // namespace

void register_flaw(Catalog& c) {
  ParamTable t;
  t.string("name", "the flaw's name (in the log, the crack analysis and group_contact_law's flaws)");
  t.number("length", units::length, "length of the flaw, tip to tip (2a)").above(0);
  t.number("aperture", units::length, "width of the slot (open: the discs whose centres lie in it are removed)").def(0.0).min(0);
  t.number("angle", units::angle, "inclination from the horizontal, counter-clockwise").def(0.0).min(-std::numbers::pi).max(std::numbers::pi);
  t.number("offset_x", units::length, "centre, to the right of the specimen's centre").def(0.0);
  t.number("offset_y", units::length, "centre, above the specimen's centre").def(0.0);
  t.boolean("closed", "closed flaw: discs kept, contacts across it unbonded (their friction: group_contact_law with flaws)").def(false);
  c.modifiers.add({"flaw", "cuts an open flaw (a slot) or lays a closed one (an unbonded surface)", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     Flaw f;
                     f.name = p.str("name");
                     // The name goes into cracks.csv, report.json and run.h5's comma-joined list.
                     if (f.name.empty() || f.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
                       p.node("name").fail("'" + f.name + "': a flaw's name is letters, digits, _ and - only");
                     if (std::find(ctx.flaw_names->begin(), ctx.flaw_names->end(), f.name) != ctx.flaw_names->end())
                       p.node("name").fail("a second flaw named " + f.name + "; give each flaw its own name");
                     ctx.flaw_names->push_back(f.name);
                     f.length = p.num("length");
                     f.aperture = p.num("aperture");
                     f.angle = p.num("angle");
                     f.closed = p.flag("closed");
                     if (!f.closed && !(f.aperture > 0))
                       p.node("aperture").fail("an open flaw needs an aperture above 0 (or closed: true)");
                     if (f.closed) ctx.closed_flaws->push_back(f.name);
                     return std::make_unique<FlawCutter>(f, Vec2(p.num("offset_x"), p.num("offset_y")), p.block());
                   }});
}

}  // namespace rockdem
