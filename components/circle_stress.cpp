#include "components/circle_stress.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "framework/measure.hpp"

namespace rockdem {

namespace {

// The largest relative change of the radii in one round (a loose packing closes in a few rounds) and the most
// steps a round cycles toward rest.
constexpr double max_round_change = 0.05;
constexpr int64_t round_steps = 20000;

// How the mean stress follows the radii: scaling every radius by 1 + ε deepens each contact by ε(rᵢ + rⱼ), so
// the mean stress rises by ε Σ kₙ(rᵢ + rⱼ)² / (2V) (a wall contact: kₙrᵢ²) before anything moves.
double sensitivity(const Simulation& sim, const Circle& c) {
  const Particles& p = sim.scene.particles;
  const ContactProbe& probe = sim.contacts->probe();
  double sum = 0;
  for (size_t k = 0; k < probe.pair_count(); ++k) {
    const auto [i, j] = probe.pair_particles(k);
    const double reach = p.radius[i] + p.radius[j];
    if ((p.pos[i] - p.pos[j]).squaredNorm() < reach * reach) sum += probe.pair_normal_stiffness(sim.scene, k) * reach * reach;
  }
  // Wall contacts: the walls' summed stiffness of the last step, times the mean square radius.
  double wall_k = 0, r2 = 0;
  for (const Wall& w : sim.scene.walls) wall_k += w.normal_stiffness;
  for (double r : p.radius) r2 += r * r;
  if (p.size() > 0) sum += wall_k * r2 / double(p.size());
  return sum / (2 * std::numbers::pi * c.radius * c.radius * sim.scene.thickness);
}

}  // namespace

std::optional<Circle> closed_circle(const std::vector<Wall>& walls) {
  if (walls.empty()) return std::nullopt;
  const ArcCircle first = arc_circle(walls[0]);
  const double r = walls[0].arc_radius, tol = 1e-9 * r;
  double span = 0;
  for (const Wall& w : walls) {
    if (w.arc_radius == 0 || std::abs(w.arc_radius - r) > tol) return std::nullopt;
    const ArcCircle k = arc_circle(w);
    if ((k.centre - first.centre).norm() > tol) return std::nullopt;
    span += 2 * std::acos(std::clamp(k.cos_half, -1.0, 1.0));
  }
  if (span < 2 * std::numbers::pi * (1 - 1e-9)) return std::nullopt;
  return Circle{first.centre, r};
}

double circle_mean_stress(const Simulation& sim, const Circle& c) {
  const ContactSums cs = sim.contacts->sums(sim.scene);
  return (cs.stress[0][0] + cs.stress[1][1]) / (2 * std::numbers::pi * c.radius * c.radius * sim.scene.thickness);
}

CircleStressOutcome hold_circle_stress(Simulation& sim, const Circle& c, const CircleStressSpec& spec) {
  Particles& p = sim.scene.particles;
  Clumps& cl = sim.scene.clumps;
  const std::vector<double> base = p.radius;
  const std::vector<Vec2> base_offset = cl.offset;  // a clump grows as a whole: its members' places too
  CircleStressOutcome out;
  out.stress = circle_mean_stress(sim, c);
  while (out.steps < spec.max_steps) {
    const double k = sensitivity(sim, c);
    const double change = k > 0 ? spec.gain * (spec.stress - out.stress) / k : max_round_change;
    const double previous = out.scale;
    out.scale *= 1 + std::clamp(change, -max_round_change, max_round_change);
    double grow = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      const double r = base[i] * out.scale;
      grow = std::max(grow, r - p.radius[i]);
      p.radius[i] = r;
    }
    // A member's surface moves by its radius's change and its centre's, the offset scaled with it.
    for (size_t k = 0; k < cl.offset.size(); ++k) {
      cl.offset[k] = base_offset[k] * out.scale;
      grow = std::max(grow, (base_offset[k].norm() + base[cl.members[k]]) * (out.scale - previous));
    }
    if (!cl.empty()) cl.refresh(p);
    sim.neighbors.note_radius_growth(grow);
    ++out.rounds;
    for (int64_t cycled = 0; out.steps < spec.max_steps && cycled < round_steps;) {
      sim.step({});
      ++out.steps, ++cycled;
      if (cycled % 100 == 0) {
        out.unbalanced_ratio = measure(sim, StrainReference{}).unbalanced_ratio;
        if (out.unbalanced_ratio > 0 && out.unbalanced_ratio < spec.equilibrium) break;
      }
    }
    out.stress = circle_mean_stress(sim, c);
    const bool at_rest = out.unbalanced_ratio > 0 && out.unbalanced_ratio < spec.equilibrium;
    if (at_rest && std::abs(out.stress / spec.stress - 1) < spec.tolerance) {
      out.settled = true;
      break;
    }
  }
  return out;
}

}  // namespace rockdem
