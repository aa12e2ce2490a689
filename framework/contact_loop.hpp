#pragma once
// The contact loop's third part: ContactForces<Law>, the forces stage compiled for one law (no virtual call
// inside). Per-contact state lives in plain arrays beside the sorted pair list and survives neighbour-list
// rebuilds by a merge. Included only where laws are instantiated (contact_laws/register.cpp): the rest of
// the engine sees the ContactModel interface.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "framework/config.hpp"
#include "framework/contact_chunks.hpp"
#include "framework/contact_geometry.hpp"
#include "framework/contact_model.hpp"
#include "framework/contact_store.hpp"
#include "framework/neighbor.hpp"
#include "framework/pair_rules.hpp"
#include "framework/random.hpp"
#include "framework/scene.hpp"

namespace rockdem {

template <class Law>
class ContactForces final : public ContactModel, public ContactProbe {
 public:
  using State = typename Law::State;
  static constexpr size_t nfields = sizeof(State) / sizeof(double);
  static_assert(sizeof(State) == nfields * sizeof(double), "law state must be plain doubles");

  ContactForces(typename Law::Params pp, typename Law::Params pw) : pp_(pp), pw_(pw) {}

  std::string law_name() const override { return Law::name(); }
  bool needs_rotation() const override {
    bool any = Law::needs_rotation(pp_) || Law::needs_rotation(pw_);
    for (const auto& o : wall_overrides_) any = any || Law::needs_rotation(o.second);
    return any;
  }

  void set_group_params(uint64_t mask, const rockdem::Params& block, double thickness) override {
    param_sets_.push_back(Law::parse(block, thickness));
    pair_rules_.push_back({mask, {}});
    pair_sets_version_ = ~uint64_t(0);
  }

  void set_flaw_params(const std::vector<std::string>& flaws, const rockdem::Params& block, double thickness) override {
    param_sets_.push_back(Law::parse(block, thickness));
    pair_rules_.push_back({0, flaws});
    pair_sets_version_ = ~uint64_t(0);
  }

  void set_grain_params(const rockdem::Params& block, double thickness) override {
    param_sets_.push_back(Law::parse(block, thickness));
    pair_rules_.push_back({0, {}, true});
    pair_sets_version_ = ~uint64_t(0);
  }

  void set_wall_params(const std::vector<std::string>& walls, const rockdem::Params& block, double thickness) override {
    wall_overrides_.push_back({walls, Law::parse(block, thickness)});
    pw_of_wall_.clear();
  }

  void sync(const NeighborList& nl) override {
    const std::vector<uint64_t> cuts = chunks_.cut_keys(pairs_);
    merge_pairs<Law>(pairs_, state_, nl.particle_pairs());
    chunks_.follow(cuts, pairs_);
    merge_pairs<Law>(wall_pairs_, wall_state_, nl.wall_pairs());
    pair_sets_version_ = ~uint64_t(0);
  }

  void compute(Scene& scene, int threads) override {
    pair_steps_ += pairs_.size();
    if (!pair_rules_.empty() && pair_sets_version_ != scene.groups_version) assign_pair_sets(scene);
    if (pw_of_wall_.size() != scene.walls.size()) resolve_wall_params(scene.walls);
    threaded_ = threads > 1 && threads < 255 && pairs_.size() > 1024;
    if (threaded_) {
      forces_parallel(scene, threads);
    } else {
      particle_forces_serial(scene.particles, scene.dt);
      wall_forces(scene);
    }
  }

  const std::vector<size_t>* particle_ranges(int threads) const override {
    return threaded_ && size_t(threads) + 1 == chunks_.particle_bounds().size() ? &chunks_.particle_bounds() : nullptr;
  }

  // One pass: each contact's force is added to both particles as soon as it is computed.
  [[gnu::noinline, gnu::aligned(64)]] void particle_forces_serial(Particles& p, double dt) {
    const uint32_t* fi = pairs_.first.data();
    const uint32_t* fj = pairs_.second.data();
    State* st = state_.data();
    Vec2* force = p.force.data();
    double* torque = p.torque.data();
    const size_t nc = pairs_.size();
    std::fill(p.force.begin(), p.force.end(), Vec2::Zero());
    std::fill(p.torque.begin(), p.torque.end(), 0.0);
    // A local copy: the compiler can keep the parameters in registers, as nothing written here aliases them.
    const typename Law::Params base = pp_;
    const bool grouped = !pair_rules_.empty();
    for (size_t c = 0; c < nc; ++c) {
      const uint32_t i = fi[c], j = fj[c];
      Vec2 fj_vec;
      double ti, tj;
      if (!evaluate(p, i, j, st[c], grouped ? params_of(c) : base, dt, events_, fj_vec, ti, tj)) continue;
      force[j] += fj_vec;
      force[i] -= fj_vec;
      torque[i] += ti;
      torque[j] += tj;
    }
  }

  // One contact: false when the pair does not interact; otherwise the force on j and the torques on i and j. A
  // bond break is appended to `events`. The pair's geometry is forced inline and a pair that neither touches nor
  // acts apart costs no square root (granular bench, one thread: 0.041 → 0.028 µs per particle-step,
  // scenarios/bench/compare_builds.sh, 2026-12-18). Inside OpenMP's outlined body this layout was the slower one
  // (7.0 against 5.4 ns per contact-step at two threads), hence the threaded pass's chunk in a function of its own.
  static bool evaluate(const Particles& p, uint32_t i, uint32_t j, State& st, const typename Law::Params& pp, double dt,
                       std::vector<BondEvent>& events, Vec2& fj_vec, double& ti, double& tj) {
    const detail::PairSeparation sep = detail::particle_pair_separation(p, i, j);
    if (!sep.touching() && !Law::acts_apart(st)) {
      Law::separate(st);
      return false;
    }
    Vec2 n;
    ContactKinematics k;
    detail::particle_pair_motion(p, i, j, dt, sep, n, k);
    respond(p, i, j, st, pp, n, k, events, fj_vec, ti, tj);
    return true;
  }
  static void respond(const Particles& p, uint32_t i, uint32_t j, State& st, const typename Law::Params& pp, const Vec2& n,
                      const ContactKinematics& k, std::vector<BondEvent>& events, Vec2& fj_vec, double& ti, double& tj) {
    const ContactForce f = Law::force(k, st, pp);
    if constexpr (Law::breaks)
      if (f.broke != BreakMode::none) events.push_back(event(p, i, j, n, k, f));
    fj_vec = f.fn * n + f.fs * perp(n);
    ti = -k.ri * f.fs - f.moment;
    tj = -k.rj * f.fs + f.moment;
  }

  // One contiguous chunk of contacts per thread, each run like the serial pass (how the chunks are cut and why
  // the result does not depend on it: framework/contact_chunks.hpp). Then each thread adds the wall contacts of
  // the particles it owns (one thread for all wrote to the other's cache), after the slots: every particle sums
  // its contacts in pair order, then its walls', as the serial pass does; the walls' sums follow in pair order.
  void forces_parallel(Scene& scene, int threads) {
    Particles& p = scene.particles;
    const double dt = scene.dt;
    chunks_.prepare(pairs_, p.size(), threads);
    if (wall_lists_version_ != chunks_.owners_version() || wall_listed_ != wall_pairs_.size()) list_walls_by_owner(threads);
    using clock = std::chrono::steady_clock;
    auto seconds_since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
#pragma omp parallel num_threads(threads)
    {
      // Chunk t runs on thread t (a smaller team than asked for, under a thread limit, shares the chunks out).
      // The first thread adds the slots (the higher chunks' shares for particles a lower chunk owns; at two
      // threads it owns them all) while, at two threads, the other adds its wall contacts; out of line, as
      // inlined they cost the contact loop its registers. The chunks balance each chunk's own work, waits left
      // out. One barrier at two threads (there were three); hand-offs by flags ran no faster alone, and 2-9
      // times slower than barriers with two runs of two threads on two cores (2026-12-24).
#pragma omp for schedule(static, 1) nowait
      for (int t = 0; t < threads; ++t) {
        const auto started = clock::now();
        run_chunk(p, dt, t);
        chunks_.add_seconds(t, seconds_since(started));
      }
#pragma omp barrier
#pragma omp master
      {
        const auto started = clock::now();
        add_slots(p, threads);
        chunks_.add_seconds(0, seconds_since(started));
      }
      if (threads > 2) {  // the slots can reach any owner but the last: each waits for them before its walls
#pragma omp barrier
      }
#pragma omp for schedule(static, 1) nowait
      for (int t = 0; t < threads; ++t) {
        const auto started = clock::now();
        add_walls_of(scene, t);
        chunks_.add_seconds(t, seconds_since(started));
      }
    }
    for (auto& w : scene.walls) w.force.setZero(), w.normal_stiffness = 0, w.contacts = 0;
    for (size_t c = 0; c < wall_pairs_.size(); ++c) {
      const WallShare& out = wall_shares_[c];
      if (!out.acts) continue;
      Wall& w = scene.walls[wall_pairs_.first[c]];
      w.force += out.on_wall;
      w.normal_stiffness += out.normal_stiffness;
      ++w.contacts;
    }
  }

  // Chunk t: the serial pass's loop, but a contact with a particle a lower chunk owns (ContactChunks::shared, a
  // few hundred of 25,000 on the granular bench) leaves that share in a slot, out of line (with the slot test on
  // every contact, the threaded pass at one thread took 1.16 × the serial). The second and last call of
  // `evaluate`: a third stopped GCC inlining it (contact_bond 25 % slower at one thread, 2026-12-24).
  [[gnu::noinline, gnu::aligned(64)]] void run_chunk(Particles& p, double dt, int t) {
    for (const ContactChunks::Run r : chunks_.zeroed(t)) {
      std::fill(p.force.begin() + r.begin, p.force.begin() + r.end, Vec2::Zero());
      std::fill(p.torque.begin() + r.begin, p.torque.begin() + r.end, 0.0);
    }
    chunks_.slots(t).clear();
    const uint32_t* fi = pairs_.first.data();
    const uint32_t* fj = pairs_.second.data();
    State* st = state_.data();
    Vec2* force = p.force.data();
    double* torque = p.torque.data();
    const uint32_t* next_shared = chunks_.shared(t).data();  // ascending, then a sentinel past every contact
    std::vector<BondEvent>& chunk_events = chunks_.events(t);
    const typename Law::Params base = pp_;
    const bool grouped = !pair_rules_.empty();
    for (size_t c = chunks_.begin(t); c < chunks_.end(t); ++c) {
      const uint32_t i = fi[c], j = fj[c];
      const bool shared = c == *next_shared;
      next_shared += shared;
      Vec2 fj_vec;
      double ti, tj;
      if (!evaluate(p, i, j, st[c], grouped ? params_of(c) : base, dt, chunk_events, fj_vec, ti, tj)) continue;
      if (!shared) [[likely]] {
        force[j] += fj_vec;
        force[i] -= fj_vec;
        torque[i] += ti;
        torque[j] += tj;
      } else {
        share(p, t, i, j, fj_vec, ti, tj);
      }
    }
  }

  // A shared contact's force: written to the particle chunk t owns, left in a slot for the other.
  [[gnu::noinline]] void share(Particles& p, int t, uint32_t i, uint32_t j, const Vec2& fj_vec, double ti, double tj) {
    const uint8_t* owner = chunks_.owners();
    std::vector<ContactChunks::Slot>& slots = chunks_.slots(t);
    if (owner[j] == t) {
      p.force[j] += fj_vec;
      p.torque[j] += tj;
    } else {
      slots.push_back({j, fj_vec, tj});
    }
    if (owner[i] == t) {
      p.force[i] -= fj_vec;
      p.torque[i] += ti;
    } else {
      slots.push_back({i, -fj_vec, ti});
    }
  }

  [[gnu::noinline]] void add_slots(Particles& p, int threads) {
    for (int t = 0; t < threads; ++t) {
      std::vector<BondEvent>& ce = chunks_.events(t);
      events_.insert(events_.end(), ce.begin(), ce.end());
      ce.clear();
    }
    for (int t = 1; t < threads; ++t)
      for (const ContactChunks::Slot& sl : chunks_.slots(t)) {
        p.force[sl.particle] += sl.force;
        p.torque[sl.particle] += sl.torque;
      }
  }
  [[gnu::noinline]] void add_walls_of(Scene& scene, int t) {
    Vec2* force = scene.particles.force.data();
    double* torque = scene.particles.torque.data();
    for (const uint32_t c : walls_of_owner_[size_t(t)]) {
      WallShare& out = wall_shares_[c];
      double ti;
      out.acts = wall_pair_force(scene, c, out.on_wall, out.normal_stiffness, ti);
      if (!out.acts) continue;
      const uint32_t i = wall_pairs_.second[c];
      force[i] -= out.on_wall;
      torque[i] += ti;
    }
  }

  // A wall pair goes to the thread that owns its particle (the first one if no particle contact touches it:
  // that thread zeroes the untouched particles' forces).
  void list_walls_by_owner(int threads) {
    walls_of_owner_.assign(size_t(threads), {});
    const uint8_t* owner = chunks_.owners();
    for (uint32_t c = 0; c < uint32_t(wall_pairs_.size()); ++c) {
      const uint8_t o = owner[wall_pairs_.second[c]];
      walls_of_owner_[o == 255 ? 0 : o].push_back(c);
    }
    wall_shares_.resize(wall_pairs_.size());
    wall_lists_version_ = chunks_.owners_version();
    wall_listed_ = wall_pairs_.size();
  }

  // Parameters of particle–particle contact c: the law's, or a rule's (framework/pair_rules.hpp).
  const typename Law::Params& params_of(size_t c) const {
    return pair_rules_.empty() ? pp_ : (pair_set_[c] ? param_sets_[pair_set_[c] - 1] : pp_);
  }
  void assign_pair_sets(const Scene& scene) const {
    pair_set_ = pair_parameter_sets(scene, pairs_, pair_rules_);
    pair_sets_version_ = scene.groups_version;
  }

  // Per-wall parameters, resolved by name once the walls exist (the last override naming a wall wins).
  void resolve_wall_params(const std::vector<Wall>& walls) const {
    pw_of_wall_.assign(walls.size(), pw_);
    for (const auto& [names, params] : wall_overrides_)
      for (size_t w = 0; w < walls.size(); ++w)
        if (std::find(names.begin(), names.end(), walls[w].name) != names.end()) pw_of_wall_[w] = params;
  }
  const typename Law::Params& wall_params(size_t w) const { return w < pw_of_wall_.size() ? pw_of_wall_[w] : pw_; }

  void wall_forces(Scene& scene) {
    Particles& p = scene.particles;
    Vec2* force = p.force.data();
    double* torque = p.torque.data();
    for (auto& w : scene.walls) w.force.setZero(), w.normal_stiffness = 0, w.contacts = 0;
    const size_t nw = wall_pairs_.size();
    for (size_t c = 0; c < nw; ++c) {
      Vec2 on_wall;
      double kn, ti;
      if (!wall_pair_force(scene, c, on_wall, kn, ti)) continue;
      Wall& w = scene.walls[wall_pairs_.first[c]];
      w.force += on_wall;
      w.normal_stiffness += kn;
      ++w.contacts;
      const uint32_t i = wall_pairs_.second[c];
      force[i] -= on_wall;
      torque[i] += ti;
    }
  }

  // Wall pair c: false when it does not interact; otherwise the force on the wall, the contact's normal
  // stiffness and the torque on the particle. Writes only the pair's own state.
  [[gnu::noinline]] bool wall_pair_force(const Scene& scene, size_t c, Vec2& on_wall, double& kn, double& ti) {
    const Wall& w = scene.walls[wall_pairs_.first[c]];
    const uint32_t i = wall_pairs_.second[c];
    Vec2 n;
    ContactKinematics k;
    if (!detail::wall_pair_kinematics(scene.particles, w, i, scene.dt, n, k)) {
      if (!Law::acts_apart(wall_state_[c])) {
        Law::separate(wall_state_[c]);
        return false;
      }
    }
    const typename Law::Params& pw = pw_of_wall_[wall_pairs_.first[c]];
    const ContactForce f = Law::force(k, wall_state_[c], pw);
    on_wall = f.fn * n + f.fs * perp(n);
    kn = Law::normal_stiffness(pw, k);
    ti = -k.ri * f.fs - f.moment;
    return true;
  }

  ContactSums sums(const Scene& scene, std::vector<double>* disc_sums = nullptr) const override {
    if (pw_of_wall_.size() != scene.walls.size()) resolve_wall_params(scene.walls);
    if (!pair_rules_.empty() && pair_sets_version_ != scene.groups_version) assign_pair_sets(scene);
    return contact_sums<Law>(scene, pairs_, state_, wall_pairs_, wall_state_, params_fn(), wall_params_fn(), disc_sums);
  }

  double critical_timestep(const Scene& scene) const override {
    if (pw_of_wall_.size() != scene.walls.size()) resolve_wall_params(scene.walls);
    if (!pair_rules_.empty() && pair_sets_version_ != scene.groups_version) assign_pair_sets(scene);
    if (!scene.clumps.empty()) return clump_critical_timestep<Law>(scene, pairs_, wall_pairs_, pp_, needs_rotation(), params_fn(), wall_params_fn());
    return disc_critical_timestep<Law>(scene, pairs_, wall_pairs_, pp_, needs_rotation(), params_fn(), wall_params_fn());
  }
  auto params_fn() const {
    return [this](size_t c) -> const typename Law::Params& { return params_of(c); };
  }
  auto wall_params_fn() const {
    return [this](size_t w) -> const typename Law::Params& { return wall_params(w); };
  }

  bool has_bonds() const override { return Law::has_bonds; }

  size_t install_bonds(const Scene& scene, const BondSelection& sel, Random& rng) override {
    if constexpr (!Law::has_bonds) return 0;
    else return bond_pairs<Law>(scene, pairs_, state_, pp_, sel, rng);
  }

  BondCounts bond_counts() const override {
    BondCounts b;
    for (const State& s : state_) {
      const int st = Law::status_of(s);
      b.intact += st == bonded;
      b.broken += st == broken;
    }
    return b;
  }

  const ContactProbe& probe() const override { return *this; }
  size_t bytes_per_contact() const override { return 2 * sizeof(uint32_t) + sizeof(State); }
  size_t pair_count() const override { return pairs_.size(); }
  ContactForce pair_force(size_t c) const override {
    return {state_[c].fn, state_[c].fs, Law::moment_of(state_[c])};
  }
  int pair_status(size_t c) const override { return Law::status_of(state_[c]); }
  std::pair<uint32_t, uint32_t> pair_particles(size_t c) const override { return {pairs_.first[c], pairs_.second[c]}; }
  double pair_normal_stiffness(const Scene& scene, size_t c) const override {
    return Law::max_normal_stiffness(pp_, scene.particles.radius[pairs_.first[c]], scene.particles.radius[pairs_.second[c]]);
  }

  int pair_parameter_set(const Scene& scene, size_t c) const override {
    if (pair_rules_.empty()) return 0;
    if (pair_sets_version_ != scene.groups_version) assign_pair_sets(scene);
    return pair_set_[c];
  }

  ContactStateBlock save(bool walls) const override {
    ContactStateBlock b;
    b.law = Law::name();
    b.fields = Law::state_fields();
    const PairList& pl = walls ? wall_pairs_ : pairs_;
    const std::vector<State>& st = walls ? wall_state_ : state_;
    b.first = pl.first;
    b.second = pl.second;
    b.values.resize(st.size() * nfields);
    if (!st.empty()) std::memcpy(b.values.data(), st.data(), st.size() * sizeof(State));
    return b;
  }

  void load(const ContactStateBlock& b, bool walls) override {
    PairList& pl = walls ? wall_pairs_ : pairs_;
    std::vector<State>& st = walls ? wall_state_ : state_;
    pl.first = b.first;
    pl.second = b.second;
    st.resize(pl.size());
    if (!st.empty()) std::memcpy(st.data(), b.values.data(), st.size() * sizeof(State));
    chunks_.invalidate();
    pair_sets_version_ = ~uint64_t(0);
  }

 private:
  static BondEvent event(const Particles& p, uint32_t i, uint32_t j, const Vec2& n, const ContactKinematics& k,
                         const ContactForce& f) {
    BondEvent e;
    e.i = i;
    e.j = j;
    e.normal = n;
    e.point = p.pos[i] + (k.ri - 0.5 * k.overlap) * n;
    e.mode = f.broke;
    e.fn = f.break_fn;
    e.fs = f.break_fs;
    e.moment = f.break_moment;
    e.energy = f.released;
    return e;
  }

  typename Law::Params pp_, pw_;
  std::vector<std::pair<std::vector<std::string>, typename Law::Params>> wall_overrides_;
  mutable std::vector<typename Law::Params> pw_of_wall_;  // a cache of wall_overrides_ by wall index
  std::vector<typename Law::Params> param_sets_;         // group overrides, in order
  std::vector<PairRule> pair_rules_;
  mutable std::vector<uint8_t> pair_set_;                // per pair: 0 the law's, k the k-th rule's
  mutable uint64_t pair_sets_version_ = ~uint64_t(0);
  PairList pairs_, wall_pairs_;
  std::vector<State> state_, wall_state_;
  ContactChunks chunks_;  // the threaded pass's split of the contacts
  bool threaded_ = false;  // whether the last pass was the threaded one (its particle ranges are current)
  struct WallShare {
    Vec2 on_wall;
    double normal_stiffness;
    bool acts;
  };
  std::vector<std::vector<uint32_t>> walls_of_owner_;  // per thread: its wall pairs, in pair order
  std::vector<WallShare> wall_shares_;                 // per wall pair: what its wall sums, in pair order
  uint64_t wall_lists_version_ = ~uint64_t(0);
  size_t wall_listed_ = ~size_t(0);
};

}  // namespace rockdem
