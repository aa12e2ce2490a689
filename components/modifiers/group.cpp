// `group`: puts particles in a named group — all of them, or those whose centre lies in a rectangle — so
// that bond installers and group contact-law parameters can single them out.
#include <sstream>

#include "framework/registry.hpp"

namespace rockdem {

namespace {

class GroupModifier final : public Modifier {
 public:
  GroupModifier(std::string name, uint64_t bit, bool region, Vec2 lo, Vec2 hi)
      : name_(std::move(name)), bit_(bit), region_(region), lo_(lo), hi_(hi) {}

  void apply(Simulation& sim) override {
    Particles& p = sim.scene.particles;
    size_t members = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec2& x = p.pos[i];
      if (!region_ || (x.x() >= lo_.x() && x.x() <= hi_.x() && x.y() >= lo_.y() && x.y() <= hi_.y())) {
        p.groups[i] |= bit_;
        ++members;
      }
    }
    ++sim.scene.groups_version;
    std::ostringstream os;
    os << "group " << name_ << ": " << members << " particles";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "group " + name_; }

 private:
  std::string name_;
  uint64_t bit_;
  bool region_;
  Vec2 lo_, hi_;
};

}  // namespace

void register_group(Catalog& c) {
  ParamTable t;
  t.string("name", "group name");
  t.number("x_min", units::length, "region: particles whose centre is inside (default: all particles)").optional();
  t.number("x_max", units::length, "region right edge").optional();
  t.number("y_min", units::length, "region bottom edge").optional();
  t.number("y_max", units::length, "region top edge").optional();
  c.modifiers.add({"group", "puts particles (all, or inside a rectangle) in a named group", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     const char* keys[4] = {"x_min", "x_max", "y_min", "y_max"};
                     int given = 0;
                     for (const char* k : keys) given += p.has(k);
                     if (given != 0 && given != 4) p.block().fail("a region needs all of x_min, x_max, y_min, y_max");
                     Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
                     if (given == 4) lo = Vec2(p.num("x_min"), p.num("y_min")), hi = Vec2(p.num("x_max"), p.num("y_max"));
                     ctx.groups_filled->push_back(p.str("name"));
                     return std::make_unique<GroupModifier>(p.str("name"), ctx.group_bit(p.str("name"), p.node("name")),
                                                            given == 4, lo, hi);
                   }});
}

}  // namespace rockdem
