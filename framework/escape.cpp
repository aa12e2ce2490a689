#include "framework/escape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/config.hpp"
#include "framework/errors.hpp"

namespace rockdem {

namespace {

struct Box {
  Vec2 lo, hi;
  bool valid = false;
  bool outside(const Vec2& x) const { return !(x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y()); }
};

// From the walls as they are now: they are saved with the state, so a resumed run sees the same box.
Box escape_box(const Scene& scene, const EscapeRule& rule) {
  Box b;
  if (scene.walls.empty()) return b;
  b.lo = b.hi = scene.walls[0].a;
  for (const Wall& w : scene.walls) {
    const WallBounds e = wall_bounds(w);
    b.lo = b.lo.cwiseMin(e.lo), b.hi = b.hi.cwiseMax(e.hi);
  }
  const Vec2 size = b.hi - b.lo;
  const double margin = rule.margin.value_or(std::max(size.x(), size.y()));
  b.lo -= Vec2(margin, margin);
  b.hi += Vec2(margin, margin);
  b.valid = true;
  return b;
}

constexpr uint8_t frozen = fix_x | fix_y | fix_rotation;

}  // namespace

EscapeRule EscapeRule::parse(const Params& p) {
  EscapeRule r;
  const std::string& a = p.str("escape");
  r.action = a == "stop" ? Action::stop : a == "ignore" ? Action::ignore : Action::freeze;
  if (p.has("escape_margin")) r.margin = p.num("escape_margin");
  return r;
}

size_t handle_escapes(Simulation& sim, const EscapeRule& rule, const std::string& phase) {
  if (rule.action == EscapeRule::Action::ignore) return 0;
  const Box box = escape_box(sim.scene, rule);
  if (!box.valid) return 0;
  Particles& p = sim.scene.particles;
  size_t fresh = 0;
  double fastest = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    // NaN fails the box test too: a disc whose state has blown up counts as gone.
    if (p.fixed[i] == frozen || !box.outside(p.pos[i])) continue;
    ++fresh;
    fastest = std::max(fastest, p.vel[i].norm());
    if (rule.action == EscapeRule::Action::freeze) {
      p.fixed[i] = frozen;
      p.vel[i].setZero();
      p.omega[i] = 0;
    }
  }
  if (fresh == 0) return 0;
  std::ostringstream os;
  os.precision(4);
  os << "phase " << phase << ": " << fresh << " disc" << (fresh == 1 ? "" : "s") << " left the box [" << box.lo.x() << ", "
     << box.hi.x() << "] x [" << box.lo.y() << ", " << box.hi.y() << "] m by step " << sim.scene.step << " (the fastest at "
     << fastest << " m/s)";
  if (rule.action == EscapeRule::Action::stop)
    throw SimulationError(os.str() + ": an impact or a bond avalanche threw them out, or the time step is unstable; "
                                     "set the phase's escape: freeze to carry on without them, or widen escape_margin");
  sim.log.warn(os.str() + "; frozen where they left it, out of the dynamics (escape: freeze)");
  return fresh;
}

size_t count_escaped(const Simulation& sim, const EscapeRule& rule) {
  const Box box = escape_box(sim.scene, rule);
  if (!box.valid) return 0;
  const Particles& p = sim.scene.particles;
  size_t n = 0;
  for (size_t i = 0; i < p.size(); ++i) n += p.fixed[i] == frozen && box.outside(p.pos[i]);
  return n;
}

}  // namespace rockdem
