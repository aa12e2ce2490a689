// `applied_load`: a force and a moment applied to a group of discs for a phase, shared equally among its
// discs: a point load on a verification beam, a dead weight, a couple. The load is added after the contact
// forces and before the integration, so it acts like any other external force; `ramp` raises it linearly from
// zero over that time so that a step load does not ring a lightly damped specimen.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/controllers/wall_selection.hpp"
#include "framework/errors.hpp"
#include "framework/controller.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

struct LoadSpec {
  std::string group;
  uint64_t bit = 0;
  Vec2 force = Vec2::Zero();  // total over the group
  double moment = 0;          // total over the group, counter-clockwise
  double ramp = 0;            // seconds from zero to the full load
};

class AppliedLoad final : public Controller {
 public:
  explicit AppliedLoad(LoadSpec s) : s_(std::move(s)) {}

  void begin(Scene& scene) override {
    members_ = group_members(scene, s_.bit, s_.group, "applied_load");
    t0_ = scene.time;
  }
  void resume(Scene& scene, const std::vector<double>& saved) override {
    members_ = group_members(scene, s_.bit, s_.group, "applied_load");
    if (saved.size() != 1) throw ConfigError("applied_load: the checkpoint does not hold the time the load started");
    t0_ = saved[0];
  }
  std::vector<double> state() const override { return {t0_}; }

  void apply(Scene& scene) override {
    const double share = s_.ramp > 0 ? std::clamp((scene.time - t0_) / s_.ramp, 0.0, 1.0) : 1.0;
    const double n = double(members_.size());
    const Vec2 f = s_.force * (share / n);
    const double m = s_.moment * share / n;
    Particles& p = scene.particles;
    for (uint32_t i : members_) {
      p.force[i] += f;
      p.torque[i] += m;
    }
  }
  void end(Scene&) override {}
  bool set(const std::string& what, double value) override {
    if (!std::isfinite(value)) throw std::invalid_argument("applied_load " + what + " must be a finite number");
    if (what == "force_x") s_.force.x() = value;
    else if (what == "force_y") s_.force.y() = value;
    else if (what == "moment") s_.moment = value;
    else return false;
    return true;
  }
  std::string kind() const override { return "applied_load"; }
  std::string describe() const override {
    std::ostringstream os;
    os << "applied_load on " << s_.group << " (" << members_.size() << " discs): force (" << s_.force.x() << ", "
       << s_.force.y() << ") N, moment " << s_.moment << " N*m";
    if (s_.ramp > 0) os << ", ramped over " << s_.ramp << " s";
    return os.str();
  }

 private:
  LoadSpec s_;
  std::vector<uint32_t> members_;
  double t0_ = 0;
};

}  // namespace

void register_applied_load(Catalog& c) {
  ParamTable t;
  t.string("group", "the loaded discs (a group modifier names them; a small region picks one disc)");
  t.number("force_x", units::force, "x component of the total force, shared equally among the discs").optional();
  t.number("force_y", units::force, "y component of the total force").optional();
  t.number("moment", units::moment, "total moment, counter-clockwise, shared equally as torques (turns discs only under a law with rotation)").optional();
  t.number("ramp", units::time, "time over which the load rises linearly from zero (0: at once)").def(0.0).min(0);
  ControllerInfo info;
  info.settings.number("force_x", units::force, "x component of the total force");
  info.settings.number("force_y", units::force, "y component of the total force");
  info.settings.number("moment", units::moment, "the total moment");
  c.controllers.add({"applied_load", "a force and a moment applied to a group of discs, shared equally", t,
                     [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Controller> {
                       LoadSpec s;
                       s.group = p.str("group");
                       s.bit = ctx.group_bit(s.group, p.node("group"));
                       if (!p.has("force_x") && !p.has("force_y") && !p.has("moment"))
                         p.block().fail("applied_load needs at least one of force_x, force_y, moment");
                       auto value = [&](const char* key) { return p.has(key) ? p.num(key) : 0.0; };
                       s.force = Vec2(value("force_x"), value("force_y"));
                       s.moment = value("moment");
                       s.ramp = p.num("ramp");
                       return std::make_unique<AppliedLoad>(std::move(s));
                     },
                     info});
}

}  // namespace rockdem
