// `clamp`: holds chosen degrees of freedom (x, y, rotation) of a group of discs for a phase, at rest or at an
// imposed velocity: the built-in end of a verification beam, a support, a disc driven along a path. A clamped
// component is imposed, not integrated, so the contact force on it is a reaction; the reaction is logged at
// the end of the phase and is not counted as unbalanced force by the `equilibrium` stop.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "components/controllers/wall_selection.hpp"
#include "framework/errors.hpp"
#include "framework/controller.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

struct ClampSpec {
  std::string group;
  uint64_t bit = 0;
  uint8_t dofs = 0;  // FixedDof bits
  Vec2 velocity = Vec2::Zero();
  double angular_velocity = 0;
};

class Clamp final : public Controller {
 public:
  explicit Clamp(ClampSpec s) : s_(std::move(s)) {}

  void begin(Scene& scene) override {
    Particles& p = scene.particles;
    members_ = group_members(scene, s_.bit, s_.group, "clamp");
    held_before_.clear();
    for (uint32_t i : members_) {
      held_before_.push_back(p.fixed[i]);
      p.fixed[i] |= s_.dofs;
      impose(p, i);
    }
  }
  // The integrator leaves an imposed velocity as it is, so setting it once would do; it is set every step so
  // that a script's change of the velocity and a disc loaded from a checkpoint need nothing special.
  void apply(Scene& scene) override {
    Particles& p = scene.particles;
    for (uint32_t i : members_) impose(p, i);
  }
  void end(Scene& scene) override {
    Particles& p = scene.particles;
    Vec2 reaction = Vec2::Zero();
    double moment = 0;
    for (size_t k = 0; k < members_.size(); ++k) {
      const uint32_t i = members_[k];
      reaction += p.force[i];
      moment += p.torque[i];
      // What was held before this clamp (another clamp, a disc frozen outside the box) stays held.
      p.fixed[i] = uint8_t((p.fixed[i] & ~s_.dofs) | held_before_[k]);
    }
    std::ostringstream os;
    os << "clamp " << s_.group << ": force on the clamped discs at the end, the support reaction with its sign reversed: (" << reaction.x() << ", "
       << reaction.y() << ") N, torque " << moment << " N*m";
    last_reaction_ = os.str();
  }
  bool set(const std::string& what, double value) override {
    if (!std::isfinite(value)) throw std::invalid_argument("clamp " + what + " must be a finite number");
    if (what == "velocity_x" && (s_.dofs & fix_x)) s_.velocity.x() = value;
    else if (what == "velocity_y" && (s_.dofs & fix_y)) s_.velocity.y() = value;
    else if (what == "angular_velocity" && (s_.dofs & fix_rotation)) s_.angular_velocity = value;
    else return false;
    return true;
  }
  std::string kind() const override { return "clamp"; }
  std::string describe() const override {
    std::ostringstream os;
    os << "clamp " << s_.group << " (" << members_.size() << " discs):";
    if (s_.dofs & fix_x) os << " x at " << s_.velocity.x() << " m/s";
    if (s_.dofs & fix_y) os << " y at " << s_.velocity.y() << " m/s";
    if (s_.dofs & fix_rotation) os << " rotation at " << s_.angular_velocity << " rad/s";
    return os.str();
  }
  std::string end_note() const override { return last_reaction_; }

 private:
  void impose(Particles& p, uint32_t i) const {
    if (s_.dofs & fix_x) p.vel[i].x() = s_.velocity.x();
    if (s_.dofs & fix_y) p.vel[i].y() = s_.velocity.y();
    if (s_.dofs & fix_rotation) p.omega[i] = s_.angular_velocity;
  }

  ClampSpec s_;
  std::vector<uint32_t> members_;
  std::vector<uint8_t> held_before_;
  std::string last_reaction_;
};

}  // namespace

void register_clamp(Catalog& c) {
  ParamTable t;
  t.string("group", "the clamped discs (a group modifier names them; a small region picks one disc)");
  t.string_list("dofs", "what is held: any of x, y, rotation").def_list({"x", "y", "rotation"});
  t.number("velocity_x", units::velocity, "imposed x velocity (needs x in dofs)").def(0.0);
  t.number("velocity_y", units::velocity, "imposed y velocity (needs y in dofs)").def(0.0);
  t.number("angular_velocity", units::angular_velocity, "imposed angular velocity, counter-clockwise (needs rotation in dofs)").def(0.0);
  ControllerInfo info;
  info.settings.number("velocity_x", units::velocity, "the imposed x velocity");
  info.settings.number("velocity_y", units::velocity, "the imposed y velocity");
  info.settings.number("angular_velocity", units::angular_velocity, "the imposed angular velocity");
  c.controllers.add({"clamp", "holds x, y and/or the rotation of a group of discs, at rest or at an imposed velocity", t,
                     [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Controller> {
                       ClampSpec s;
                       s.group = p.str("group");
                       s.bit = ctx.group_bit(s.group, p.node("group"));
                       for (const std::string& d : p.list("dofs")) {
                         const uint8_t bit = d == "x" ? fix_x : d == "y" ? fix_y : d == "rotation" ? fix_rotation : 0;
                         if (!bit) p.node("dofs").fail("unknown degree of freedom '" + d + "', expected x, y or rotation");
                         if (s.dofs & bit) p.node("dofs").fail("'" + d + "' is listed twice");
                         s.dofs |= bit;
                       }
                       if (!s.dofs) p.node("dofs").fail("clamp needs at least one of x, y, rotation");
                       const std::pair<const char*, uint8_t> needs[3] = {{"velocity_x", fix_x}, {"velocity_y", fix_y}, {"angular_velocity", fix_rotation}};
                       for (const auto& [key, bit] : needs)
                         if (p.num(key) != 0 && !(s.dofs & bit))
                           p.node(key).fail(std::string(key) + " is imposed only on a clamped degree of freedom: add it to dofs");
                       s.velocity = Vec2(p.num("velocity_x"), p.num("velocity_y"));
                       s.angular_velocity = p.num("angular_velocity");
                       return std::make_unique<Clamp>(std::move(s));
                     },
                     info});
}

}  // namespace rockdem
