// `floaters`: floater elimination of Potyondy & Cundall's (2004) material genesis. A floater is a disc with
// fewer than `min_contacts` contacts (a wall contact counts), by the contact criterion of the bond installer:
// gap between the surfaces below `gap` (0: touching or overlapping). Each round, every floater is moved and
// enlarged onto the circle that meets three of its nearest neighbours (or walls, an arc as its circle) at a
// target gap — half the criterion's gap inside it; for the touching criterion, the assembly's mean overlap —
// choosing the three that enlarge it least, never shrinking it, never beyond `max_growth` of its radius and
// overlapping nothing else. A floater no such circle fits is enlarged by at most `growth` of its radius toward
// its min_contacts-th nearest surface. The assembly is then cycled to rest (the box walls holding `stress`, or
// still) and the count redone, until no floater is left or `max_rounds` is reached. Placing a floater where it
// just meets its neighbours, rather than growing it into them, puts no force into stiff contacts: the rest of
// the packing stays where it was. Masses follow the new radii.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <Eigen/Dense>

#include "components/analysis/homogeneity.hpp"
#include "components/circle_stress.hpp"
#include "framework/config.hpp"
#include "framework/controller.hpp"
#include "framework/errors.hpp"
#include "framework/material.hpp"
#include "framework/measure.hpp"
#include "framework/modifier.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

namespace {

struct FloaterSpec {
  int min_contacts = 3;
  double gap = 0, growth = 0.05, max_growth = 0.3;
  int64_t cycles = 50000, max_rounds = 20;
  double equilibrium = 1e-4;
  double stress = 0;  // 0: the walls stay where they are
};

class Floaters final : public Modifier {
 public:
  Floaters(FloaterSpec s, BuildContext ctx, ConfigNode block) : s_(s), ctx_(std::move(ctx)), block_(std::move(block)) {}

  void apply(Simulation& sim) override {
    // A servo translates its walls: it holds a stress on a box. Inside a circle of arcs (circle_expansion's) the
    // radii are scaled to hold it instead; other arcs cannot hold one.
    const std::optional<Circle> circle = closed_circle(sim.scene.walls);
    for (const Wall& w : sim.scene.walls)
      if (w.arc_radius != 0 && s_.stress > 0 && !circle)
        block_.child("stress").fail("floaters: wall '" + w.name + "' is an arc, and the walls are not a circle whose stress the radii can hold; leave out stress (the walls stay still)");
    Particles& p = sim.scene.particles;
    // The radii before, kept in step with the common scaling of a circle's stress (which enlarges no floater).
    std::vector<double> original = p.radius;
    const size_t before = count(sim);
    size_t now = before;
    int64_t rounds = 0, cycled_total = 0, unsettled_rounds = 0;
    std::unique_ptr<Controller> servo = s_.stress > 0 && !circle ? make_servo(sim.scene) : nullptr;
    const double saved_damping = sim.scene.local_damping;
    while (now > 0 && rounds < s_.max_rounds) {
      ++rounds;
      if (!enlarge(sim, original)) break;  // no floater fits anywhere nor can grow: more rounds change nothing
      sim.begin_phase();                   // radii and masses changed: fresh candidates and time step
      sim.scene.local_damping = 0.7;
      std::vector<Controller*> cs;
      if (servo) {
        servo->begin(sim.scene);
        cs.push_back(servo.get());
      }
      // To rest, so that the count that follows is of a settled packing (the phase after it then has
      // nothing left to move).
      // These steps are the modifier's, not the phase's: the log counts them, and says whether a round ended at
      // `cycles` instead of at rest, so that a genesis's cost and its unsettled rounds are not hidden.
      int64_t cycled = 0;
      bool settled = false;
      if (circle && s_.stress > 0) {
        const CircleStressOutcome held = hold_circle_stress(sim, *circle, {s_.stress, s_.equilibrium, 0.01, 1.0, s_.cycles});
        for (double& r : original) r *= held.scale;
        assign_masses(p, ctx_.material, sim.scene.thickness);
        cycled = held.steps;
        settled = held.settled;
      } else {
        for (int64_t k = 1; k <= s_.cycles; ++k) {
          sim.step(cs);
          cycled = k;
          if (k % 100 == 0) {
            const Measures m = measure(sim, StrainReference{});
            settled = m.unbalanced_ratio > 0 && m.unbalanced_ratio < s_.equilibrium && (!servo || servo->relative_error(sim.scene) < 0.01);
            if (settled) break;
          }
        }
      }
      cycled_total += cycled;
      unsettled_rounds += !settled;
      if (servo) servo->end(sim.scene);
      for (Vec2& v : p.vel) v = Vec2::Zero();
      std::fill(p.omega.begin(), p.omega.end(), 0.0);
      sim.scene.local_damping = saved_damping;
      now = count(sim);
      sim.log.line("floaters: round " + std::to_string(rounds) + ": " + std::to_string(placed_) + " placed on a circle meeting three neighbours, " +
                   std::to_string(stepped_) + " grown a step (so far); " + std::to_string(now) + " left; " +
                   (settled ? "at rest after " + std::to_string(cycled) + " steps"
                            : "not at rest after " + std::to_string(cycled) + " steps (cycles)"));
    }
    size_t grown = 0;
    double largest = 0, added = 0, solid = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      solid += original[i] * original[i];
      if (p.radius[i] > original[i]) {
        ++grown;
        largest = std::max(largest, p.radius[i] / original[i] - 1);
        added += p.radius[i] * p.radius[i] - original[i] * original[i];
      }
    }
    if (rounds > 0) sim.begin_phase();
    std::ostringstream os;
    os << "floaters: " << before << " discs with fewer than " << s_.min_contacts << " contacts (gap below " << s_.gap
       << " m) before, " << now << " after " << rounds << " rounds of " << cycled_total << " steps";
    if (unsettled_rounds > 0) os << " (" << unsettled_rounds << " of them ended at `cycles`, not at rest)";
    os << "; " << grown << " discs enlarged, by up to "
       << 100 * largest << " %, the solid area by " << 100 * added / solid << " %";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "floater elimination"; }

 private:
  size_t count(const Simulation& sim) const {
    const Particles& p = sim.scene.particles;
    auto contacts = analysis::find_contacts(p.pos, p.radius, sim.scene.walls, s_.gap);
    auto counts = analysis::contact_counts(p.size(), contacts);
    return size_t(std::count_if(counts.begin(), counts.end(), [&](int c) { return c < s_.min_contacts; }));
  }

  // A neighbour of a floater: a disc (centre, radius), a straight wall (a point on it and the unit normal into
  // the specimen) or an arc wall seen from inside its circle (centre, radius), with the surface gap to the
  // floater as it stands.
  enum class Kind { disc, line, arc };
  struct Neighbour {
    Kind kind;
    Vec2 c, n;
    double r, gap;
  };

  // The surface gap from a circle (x, ρ) to a neighbour, and its gradient in (x, y, ρ).
  static double gap_to(const Neighbour& o, const Vec2& x, double rho, Eigen::RowVector3d* gradient = nullptr) {
    if (o.kind == Kind::line) {
      if (gradient) *gradient << o.n.x(), o.n.y(), -1;
      return (x - o.c).dot(o.n) - rho;
    }
    const Vec2 d = x - o.c;
    const double dist = d.norm();
    const double sign = o.kind == Kind::disc ? 1 : -1;  // inside an arc's circle the gap closes as x leaves the centre
    if (gradient) *gradient << sign * d.x() / dist, sign * d.y() / dist, -1;
    return o.kind == Kind::disc ? dist - rho - o.r : o.r - dist - rho;
  }

  // Solves for the circle (x, y, ρ) at surface gap g from each of three neighbours (a neighbour it touches
  // already keeps the overlap it has) by Newton's method from the floater's own circle; false when it does
  // not converge.
  static bool tangent_circle(const Neighbour* nb[3], double target, Vec2& x, double& rho) {
    for (int it = 0; it < 50; ++it) {
      Eigen::Matrix3d J;
      Eigen::Vector3d f;
      for (int k = 0; k < 3; ++k) {
        if (nb[k]->kind != Kind::line && (x - nb[k]->c).norm() <= 0) return false;
        Eigen::RowVector3d gradient;
        f[k] = gap_to(*nb[k], x, rho, &gradient) - std::min(target, nb[k]->gap);
        J.row(k) = gradient;
      }
      if (f.cwiseAbs().maxCoeff() < 1e-9 * std::max(rho, 1e-300)) return rho > 0;
      const Eigen::Vector3d step = J.fullPivLu().solve(-f);
      if (!step.allFinite()) return false;
      x += Vec2(step[0], step[1]);
      rho += step[2];
    }
    return false;
  }

  // Places every floater on the circle tangent (at the target gap) to three of its nearest neighbours — it
  // moves into its cage and grows to fill it, never shrinks, overlaps nothing else — choosing the triple that
  // changes its radius least; a floater no such circle fits is enlarged by a step instead. Returns false when
  // no floater could change.
  bool enlarge(Simulation& sim, const std::vector<double>& original) {
    Particles& p = sim.scene.particles;
    const auto contacts = analysis::find_contacts(p.pos, p.radius, sim.scene.walls, s_.gap);
    const auto counts = analysis::contact_counts(p.size(), contacts);
    // The target gap: inside the criterion by half its tolerance; for the touching criterion, the assembly's
    // mean overlap, so that a placed floater carries a typical contact force rather than a shock.
    double target = 0.5 * s_.gap;
    if (s_.gap == 0) {
      double sum = 0;
      size_t k = 0;
      for (const auto& c : analysis::find_contacts(p.pos, p.radius, {}, 0)) {
        sum += p.radius[c.i] + p.radius[size_t(c.j)] - (p.pos[size_t(c.j)] - p.pos[c.i]).norm();
        ++k;
      }
      target = k ? -sum / double(k) : -1e-9 * original[0];
    }
    double reach = 0;
    for (size_t i = 0; i < p.size(); ++i) reach = std::max(reach, 2 * s_.max_growth * original[i] + 2 * p.radius[i]);
    const double tol = analysis::contact_tolerance(s_.gap);
    bool any = false;
    for (size_t i = 0; i < p.size(); ++i) {
      // A clump member is not moved alone: it would break its body (floaters are discs only).
      if (counts[i] >= s_.min_contacts || p.fixed[i] || p.clump[i] >= 0) continue;
      // Neighbours within reach, from the current positions (earlier floaters of this round already moved).
      std::vector<Neighbour> nb;
      for (size_t j = 0; j < p.size(); ++j) {
        if (j == i) continue;
        const double g = (p.pos[j] - p.pos[i]).norm() - p.radius[i] - p.radius[j];
        if (g < reach) nb.push_back({Kind::disc, p.pos[j], Vec2::Zero(), p.radius[j], g});
      }
      for (const Wall& w : sim.scene.walls) {
        Neighbour o{Kind::line, w.a, w.inward, 0, 0};
        if (w.arc_radius != 0) {
          // An arc is its circle where the floater faces it; beyond its ends it is another arc's, or nothing's.
          const ArcCircle k = arc_circle(w);
          const Vec2 d = p.pos[i] - k.centre;
          if (-d.dot(w.inward) < k.cos_half * d.norm()) continue;
          o = {Kind::arc, k.centre, Vec2::Zero(), w.arc_radius, 0};
        }
        o.gap = gap_to(o, p.pos[i], p.radius[i]);
        if (o.gap < reach) nb.push_back(o);
      }
      std::sort(nb.begin(), nb.end(), [](const Neighbour& a, const Neighbour& b) { return a.gap < b.gap; });
      // A circle meets three neighbours: more than three contacts are left to the growth steps.
      const size_t k = s_.min_contacts <= 3 ? std::min<size_t>(nb.size(), 8) : 0;
      const double deepest = std::min({target, 0.0, nb.empty() ? 0.0 : nb[0].gap});
      double best_change = 1e300, best_r = 0;
      Vec2 best_x = p.pos[i];
      const double r0 = original[i], rmax = r0 * (1 + s_.max_growth);
      for (size_t a = 0; a < k; ++a)
        for (size_t b = a + 1; b < k; ++b)
          for (size_t c = b + 1; c < k; ++c) {
            const Neighbour* tri[3] = {&nb[a], &nb[b], &nb[c]};
            Vec2 x = p.pos[i];
            double rho = p.radius[i];
            if (!tangent_circle(tri, target, x, rho)) continue;
            if (rho < p.radius[i] * (1 - 1e-12) || rho > rmax || (x - p.pos[i]).norm() > 2 * p.radius[i]) continue;
            // No new force and none released: a neighbour it presses on now (a floater wedged in a chain of
            // force) stays pressed, no deeper than the deepest overlap it has; any other stays clear of it
            // (for the touching criterion: no deeper than the target overlap).
            bool clear = true;
            for (const Neighbour& o : nb) {
              const double g = gap_to(o, x, rho);
              const double slack = 1e-9 * rho;
              if (o.gap < 0 ? (g < deepest - slack || g > slack) : g < std::min(target, 0.0) - slack) {
                clear = false;
                break;
              }
            }
            if (!clear) continue;
            const double change = rho - p.radius[i];
            if (change < best_change) best_change = change, best_r = rho, best_x = x;
          }
      if (best_r > 0) {
        ++placed_;
        p.pos[i] = best_x;
        p.radius[i] = best_r;
      } else {
        // No cage fits: a step of growth toward the min_contacts-th nearest surface, and cycling settles it.
        const double room = rmax - p.radius[i];
        if (room <= 0 || nb.size() < size_t(s_.min_contacts)) continue;
        const double need = nb[size_t(s_.min_contacts - 1)].gap - tol + std::max(0.0, -target);
        // Never deeper into its nearest neighbour than a placed floater goes: growth that pushes would shake
        // the packing around it and make new floaters.
        const double dr = std::min({need, s_.growth * r0, room, nb[0].gap - std::min(target, 0.0)});
        if (dr <= 0) continue;
        p.radius[i] += dr;
        ++stepped_;
      }
      assign_mass(p, i, ctx_.material, sim.scene.thickness);
      any = true;
    }
    return any;
  }

  std::unique_ptr<Controller> make_servo(const Scene& scene) const {
    std::vector<std::string> names;
    for (const char* n : {"left", "right", "bottom", "top"})
      if (scene.wall_index(n) >= 0) names.push_back(n);
    if (names.empty()) throw SimulationError("floaters: stress is given but the specimen has no left, right, bottom or top wall");
    YAML::Node block;
    block["walls"] = names;
    block["stress"] = s_.stress;
    ConfigNode node = ConfigTree::from_yaml(block, "floaters");
    const auto* e = Catalog::get().controllers.find("servo_wall");
    return e->make(e->table.read(node), ctx_);
  }

  FloaterSpec s_;
  BuildContext ctx_;
  ConfigNode block_;  // where a refusal points: the floaters' block of the scenario
  size_t placed_ = 0, stepped_ = 0;  // over all rounds, for the log
};

}  // namespace

void register_floaters(Catalog& c) {
  ParamTable t;
  t.integer("min_contacts", "a disc with fewer contacts than this (a wall contact counts) is a floater (above 3, it is reached by growth steps only)").def(int64_t(3)).min(1);
  t.number("gap", units::length, "contact criterion: surface gap below this (0: touching or overlapping); give the bond installer's gap").def(0.0).min(0);
  t.number("growth", units::none, "largest enlargement of a floater's radius per round, a fraction of its radius").def(0.05).above(0).below(1);
  t.number("max_growth", units::none, "largest enlargement in all, a fraction of its radius").def(0.3).above(0).below(1);
  t.integer("cycles", "limit on the steps the assembly is cycled to rest after each round").def(int64_t(50000)).min(1);
  t.number("equilibrium", units::none, "at rest when mean unbalanced / mean contact force is below this").def(1e-4).above(0).below(1);
  t.integer("max_rounds", "limit on the rounds of enlargement and cycling").def(int64_t(20)).min(1);
  t.number("stress", units::stress, "isotropic stress the box walls hold while cycling, or inside a circle of arcs the radii, scaled together (default: the walls stay still)").optional().above(0);
  c.modifiers.add({"floaters", "enlarges discs with fewer than N contacts until they have N (floater elimination)", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     FloaterSpec s;
                     s.min_contacts = int(p.integer("min_contacts"));
                     s.gap = p.num("gap");
                     s.growth = p.num("growth");
                     s.max_growth = p.num("max_growth");
                     if (s.growth > s.max_growth) p.node("growth").fail("growth per round must not exceed max_growth");
                     s.cycles = p.integer("cycles");
                     s.equilibrium = p.num("equilibrium");
                     s.max_rounds = p.integer("max_rounds");
                     if (p.has("stress")) s.stress = p.num("stress");
                     return std::make_unique<Floaters>(s, ctx, p.block());
                   }});
}

}  // namespace rockdem
