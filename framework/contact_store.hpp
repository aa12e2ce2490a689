#pragma once
// The pieces of the contact loop (contact_loop.hpp) that do not need its class: the merge that carries contact
// state across neighbour-list rebuilds, the critical time step (of free discs, and of a scene with rigid
// clumps), the sums over contacts that measurements read, and the installation of bonds (`bond_pairs`).
// `params_of(c)` and `wall_params(w)` give each contact's parameters.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "framework/contact_geometry.hpp"
#include "framework/contact_model.hpp"
#include "framework/neighbor.hpp"
#include "framework/random.hpp"
#include "framework/scene.hpp"

namespace rockdem {

// Keeps the state of pairs present in both lists; pairs whose law still acts apart (bonds) are kept even
// when they left the candidate list. Both lists are sorted, so one pass suffices.
template <class Law>
void merge_pairs(PairList& pairs, std::vector<typename Law::State>& state, const PairList& fresh) {
  using State = typename Law::State;
  PairList out;
  std::vector<State> out_state;
  out.first.reserve(fresh.size());
  out.second.reserve(fresh.size());
  out_state.reserve(fresh.size());
  size_t a = 0, b = 0;
  auto key = [](const PairList& l, size_t k) { return (uint64_t(l.first[k]) << 32) | l.second[k]; };
  while (a < pairs.size() || b < fresh.size()) {
    bool take_old = b == fresh.size() || (a < pairs.size() && key(pairs, a) < key(fresh, b));
    bool take_new = a == pairs.size() || (b < fresh.size() && key(fresh, b) < key(pairs, a));
    if (take_old) {
      if (Law::acts_apart(state[a])) {
        out.first.push_back(pairs.first[a]);
        out.second.push_back(pairs.second[a]);
        out_state.push_back(state[a]);
      }
      ++a;
    } else if (take_new) {
      out.first.push_back(fresh.first[b]);
      out.second.push_back(fresh.second[b]);
      out_state.push_back(State{});
      ++b;
    } else {
      out.first.push_back(fresh.first[b]);
      out.second.push_back(fresh.second[b]);
      out_state.push_back(state[a]);
      ++a;
      ++b;
    }
  }
  pairs = std::move(out);
  state = std::move(out_state);
}

// Without clumps: each disc's translational stiffness is the sum over its contacts of the larger of kn and ks,
// its rotational one Σ ks·r² + k_rot (counted only when the law needs the rotation).
template <class Law, class ParamsOf, class WallParamsOf>
double disc_critical_timestep(const Scene& scene, const PairList& pairs, const PairList& wall_pairs, const typename Law::Params& law_params,
                              bool rotation, ParamsOf params_of, WallParamsOf wall_params) {
  const Particles& p = scene.particles;
  const size_t n = p.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  for (size_t c = 0; c < pairs.size(); ++c) {
    const uint32_t i = pairs.first[c], j = pairs.second[c];
    const typename Law::Params& pc = params_of(c);
    double kn = Law::max_normal_stiffness(pc, p.radius[i], p.radius[j]);
    double ks = Law::max_shear_stiffness(pc, p.radius[i], p.radius[j]);
    kt[i] += std::max(kn, ks);
    kt[j] += std::max(kn, ks);
    const double krot = Law::max_rotational_stiffness(pc, 2 * p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]));
    kr[i] += ks * p.radius[i] * p.radius[i] + krot;
    kr[j] += ks * p.radius[j] * p.radius[j] + krot;
  }
  for (size_t c = 0; c < wall_pairs.size(); ++c) {
    const uint32_t i = wall_pairs.second[c];
    const typename Law::Params& pw = wall_params(wall_pairs.first[c]);
    double kn = Law::max_normal_stiffness(pw, p.radius[i], 0);
    double ks = Law::max_shear_stiffness(pw, p.radius[i], 0);
    kt[i] += std::max(kn, ks);
    kr[i] += ks * p.radius[i] * p.radius[i] + Law::max_rotational_stiffness(pw, p.radius[i]);
  }
  double best = 1e300;
  for (size_t i = 0; i < n; ++i) {
    // A particle with no neighbour yet will meet at least one: count one contact.
    double k = std::max(kt[i], Law::max_normal_stiffness(law_params, p.radius[i], p.radius[i]));
    best = std::min(best, std::sqrt(p.mass[i] / k));
    if (rotation && kr[i] > 0) best = std::min(best, std::sqrt(p.inertia[i] / kr[i]));
  }
  return best;
}

// With clumps, per body: a clump's translational stiffness is the sum over its members' contacts, its
// rotational one Σ k·ℓ² + k_rot with ℓ the contact point's lever arm about the clump's centroid, against
// the clump's own mass and inertia; free discs as disc_critical_timestep counts them.
template <class Law, class ParamsOf, class WallParamsOf>
double clump_critical_timestep(const Scene& scene, const PairList& pairs, const PairList& wall_pairs, const typename Law::Params& law_params,
                             bool rotation, ParamsOf params_of, WallParamsOf wall_params) {
  const Particles& p = scene.particles;
  const Clumps& cl = scene.clumps;
  const size_t n = p.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);  // per free disc, or at the clump's first member
  auto body = [&](uint32_t i) { return p.clump[i] < 0 ? i : cl.members[cl.first[size_t(p.clump[i])]]; };
  auto add = [&](uint32_t i, const Vec2& point, double kn, double ks, double krot) {
    const uint32_t b = body(i);
    kt[b] += std::max(kn, ks);
    if (p.clump[i] < 0) kr[b] += ks * p.radius[i] * p.radius[i] + krot;
    else kr[b] += std::max(kn, ks) * (point - cl.pos[size_t(p.clump[i])]).squaredNorm() + krot;
  };
  for (size_t c = 0; c < pairs.size(); ++c) {
    const uint32_t i = pairs.first[c], j = pairs.second[c];
    const typename Law::Params& pc = params_of(c);
    const double kn = Law::max_normal_stiffness(pc, p.radius[i], p.radius[j]);
    const double ks = Law::max_shear_stiffness(pc, p.radius[i], p.radius[j]);
    const double krot = Law::max_rotational_stiffness(pc, 2 * p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]));
    const Vec2 d = p.pos[j] - p.pos[i];
    const double len = d.norm();
    const Vec2 point = len > 0 ? Vec2(p.pos[i] + p.radius[i] / len * d) : p.pos[i];
    add(i, point, kn, ks, krot);
    add(j, point, kn, ks, krot);
  }
  for (size_t c = 0; c < wall_pairs.size(); ++c) {
    const uint32_t i = wall_pairs.second[c];
    const typename Law::Params& pw = wall_params(wall_pairs.first[c]);
    const Vec2 point = closest_on_wall(scene.walls[wall_pairs.first[c]], p.pos[i]);
    add(i, point, Law::max_normal_stiffness(pw, p.radius[i], 0), Law::max_shear_stiffness(pw, p.radius[i], 0),
        Law::max_rotational_stiffness(pw, p.radius[i]));
  }
  double best = 1e300;
  for (size_t i = 0; i < n; ++i) {
    const double k_one = Law::max_normal_stiffness(law_params, p.radius[i], p.radius[i]);
    if (p.clump[i] < 0) {
      const double k = std::max(kt[i], k_one);
      best = std::min(best, std::sqrt(p.mass[i] / k));
      if (rotation && kr[i] > 0) best = std::min(best, std::sqrt(p.inertia[i] / kr[i]));
    } else if (body(i) == i) {
      // A clump with no neighbour yet will meet one at its reach.
      const size_t c = size_t(p.clump[i]);
      const double reach = cl.reach[c];
      // Translation and rotation are coupled through the lever arms (a contact off the centroid line moves
      // both): a single contact at lever a has ω² = k/M + k·a²/I, and the sum bounds the highest
      // frequency of many, so the step uses it rather than the smaller of the two alone.
      const double k = std::max(kt[i], k_one);
      const double w2 = k / cl.mass[c] + std::max(kr[i], k_one * reach * reach) / cl.inertia[c];
      best = std::min(best, 1 / std::sqrt(w2));
    }
  }
  return best;
}

// The sums over touching contacts (and bonds apart) that measurements read; `disc_sums`, when given, each
// disc's share of the stress (ContactModel::sums).
template <class Law, class ParamsOf, class WallParamsOf>
ContactSums contact_sums(const Scene& scene, const PairList& pairs, const std::vector<typename Law::State>& state, const PairList& wall_pairs,
                         const std::vector<typename Law::State>& wall_state, ParamsOf params_of, WallParamsOf wall_params,
                         std::vector<double>* disc_sums) {
  using State = typename Law::State;
  const Particles& p = scene.particles;
  ContactSums out;
  const bool clumped = !scene.clumps.empty();
  if (disc_sums) disc_sums->assign(4 * p.size(), 0.0);
  auto add = [&](uint32_t i, const Vec2& branch, const Vec2& f) {  // i's branch to the contact, the force on i
    const double m[4] = {branch.x() * f.x(), branch.x() * f.y(), branch.y() * f.x(), branch.y() * f.y()};
    for (int k = 0; k < 4; ++k) out.stress[k / 2][k % 2] -= m[k];
    for (int k = 0; disc_sums && k < 4; ++k) (*disc_sums)[4 * size_t(i) + k] -= m[k];
  };
  for (size_t c = 0; c < pairs.size(); ++c) {
    const uint32_t i = pairs.first[c], j = pairs.second[c];
    Vec2 n;
    ContactKinematics k{};
    bool touching = detail::particle_pair_kinematics(p, i, j, scene.dt, n, k);
    if (!touching && !Law::acts_apart(state[c])) continue;
    const State& s = state[c];
    const Vec2 fj = s.fn * n + s.fs * perp(n);
    ++out.particle_contacts;
    out.max_overlap_ratio = std::max(out.max_overlap_ratio, k.overlap / std::min(p.radius[i], p.radius[j]));
    out.sum_force += fj.norm();
    if (clumped) {  // the branch from the body's centre: a member alone is not in equilibrium, its clump is
      const Vec2 point = p.pos[i] + p.radius[i] * n;
      add(i, point - body_centre(p, scene.clumps, i), -fj);
      add(j, point - body_centre(p, scene.clumps, j), fj);
    } else {
      add(i, p.radius[i] * n, -fj);
      add(j, -p.radius[j] * n, fj);
    }
    k.ri = p.radius[i];
    k.rj = p.radius[j];
    out.strain_energy += Law::strain_energy(s, k, params_of(c));
  }
  for (size_t c = 0; c < wall_pairs.size(); ++c) {
    const Wall& w = scene.walls[wall_pairs.first[c]];
    const uint32_t i = wall_pairs.second[c];
    Vec2 n;
    ContactKinematics k{};
    bool touching = detail::wall_pair_kinematics(p, w, i, scene.dt, n, k);
    if (!touching && !Law::acts_apart(wall_state[c])) continue;
    const State& s = wall_state[c];
    const Vec2 on_wall = s.fn * n + s.fs * perp(n);
    ++out.wall_contacts;
    out.max_overlap_ratio = std::max(out.max_overlap_ratio, k.overlap / p.radius[i]);
    out.sum_force += on_wall.norm();
    add(i, clumped ? Vec2(p.pos[i] + p.radius[i] * n - body_centre(p, scene.clumps, i)) : Vec2(p.radius[i] * n), -on_wall);
    k.ri = p.radius[i];
    out.strain_energy += Law::strain_energy(s, k, wall_params(wall_pairs.first[c]));
  }
  return out;
}

// Bonds the pairs that `sel` picks and are not bonded yet (the law's `make_bond` at the pair's overlap, scaled by
// the scatter's draw); returns how many.
template <class Law>
size_t bond_pairs(const Scene& scene, const PairList& pairs, std::vector<typename Law::State>& state, const typename Law::Params& params,
                  const BondSelection& sel, Random& rng) {
  const Particles& p = scene.particles;
  size_t made = 0;
  Random skip(sel.unbonded_seed);
  for (size_t c = 0; c < pairs.size(); ++c) {
    const uint32_t i = pairs.first[c], j = pairs.second[c];
    if (Law::status_of(state[c]) == bonded) continue;
    const double gap = (p.pos[j] - p.pos[i]).norm() - p.radius[i] - p.radius[j];
    if (gap >= std::max(sel.gap, (sel.range - 1) * (p.radius[i] + p.radius[j]))) continue;
    if (sel.groups && (!(p.groups[i] & sel.groups) || !(p.groups[j] & sel.groups))) continue;
    if (sel.region) {
      auto inside = [&](const Vec2& x) {
        return x.x() >= sel.lo.x() && x.x() <= sel.hi.x() && x.y() >= sel.lo.y() && x.y() <= sel.hi.y();
      };
      if (!inside(p.pos[i]) || !inside(p.pos[j])) continue;
    }
    if (params.scatter.unbonded_fraction > 0 && skip.uniform() < params.scatter.unbonded_fraction) continue;
    const double factor = params.scatter.draw(rng);  // draws nothing without scatter
    // Nothing bonds across a flaw: a closed one is a surface of no cohesion, and discs either side of an
    // open slot narrower than their diameters would otherwise bridge it. Tested after both draws, so that
    // the other pairs draw what they would without the flaw.
    if (std::any_of(scene.flaws.begin(), scene.flaws.end(), [&](const Flaw& f) { return f.crosses(p.pos[i], p.pos[j]); }))
      continue;
    Law::make_bond(state[c], -gap, factor);
    ++made;
  }
  return made;
}

}  // namespace rockdem
