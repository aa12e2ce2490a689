#include "framework/scenario.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/hdf5_io.hpp"
#include "framework/locations.hpp"
#include "framework/lua_phase_script.hpp"
#include "framework/resources.hpp"

namespace rockdem {

namespace {

// Reads `selector` from a component block and finds the registered component of that name.
template <class Reg>
const typename Reg::Entry& select(const Reg& reg, const ConfigNode& block, const std::string& selector,
                                  const std::string& kind) {
  if (!block.is_map()) block.fail("expected a map with '" + selector + "' naming the " + kind);
  ConfigNode sel = block.child(selector);
  if (!sel.defined()) sel.fail("missing, expected the " + kind + " name, one of: " + reg.names());
  const auto* e = reg.find(sel.as_string());
  if (!e) sel.fail("unknown " + kind + " '" + sel.as_string() + "', expected one of: " + reg.names());
  return *e;
}

std::string file_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

Scenario Scenario::build(ConfigNode root, bool unsafe_lua) {
  Scenario sc;
  sc.root_ = root;
  const Catalog& cat = Catalog::get();
  if (root.has("contact_test")) root.child("contact_test").fail("this file is a two-particle contact test: run it with `rockdem contact`");
  Params top = scenario_table().read(root);
  sc.name_ = top.has("name") ? top.str("name") : file_stem(root.source().file);
  sc.ctx_.specimens = &scenario_specimen_builder();
  sc.ctx_.seed = uint64_t(top.integer("seed"));
  sc.ctx_.thickness = top.num("thickness");
  sc.ctx_.scenario_dir = top.has("scenario_folder") ? top.str("scenario_folder")
                                                    : std::filesystem::path(root.source().file).parent_path().string();
  if (top.has("targets")) sc.targets_file_ = scenario_file_or_fail(top.node("targets"), sc.ctx_.scenario_dir, "targets file");
  sc.checkpoint_every_ = uint64_t(checkpoint_table().read(root.child("checkpoint")).integer("every"));

  Params mat = material_table().read(root.child("material"));
  sc.ctx_.material.density = mat.num("density");
  sc.ctx_.material.mass_model = mat.str("mass_model") == "sphere" ? MassModel::sphere : MassModel::disc;

  auto sim = std::make_unique<Simulation>();
  sim->seed = sc.ctx_.seed;
  sim->scene.thickness = sc.ctx_.thickness;
  Params integ = integration_table().read(root.child("integration"));
  if (integ.has("timestep")) sim->fixed_dt = integ.num("timestep");
  sim->dt_safety = integ.num("safety");
  sim->scene.local_damping = integ.num("local_damping");
  Params nb = neighbor_table().read(root.child("neighbor"));
  if (nb.has("skin")) sim->skin_setting = nb.num("skin");

  // Contact law; the wall block inherits every parameter it does not set, and so does the packing block.
  ConfigNode law_node = root.child("contact_law");
  const auto& law = select(cat.contact_laws, law_node, "name", "contact law");
  Params pp = law.table.read(law_node, {"name"});
  auto inheriting = [&](const ConfigNode& parent) {
    ParamTable t = law.table;
    for (ParamSpec& s : t.specs())
      if (parent.has(s.name)) {
        // emplace, not `=`: a yaml-cpp node is a handle, and assigning to the copied table's default would
        // write through into the catalogue's own table, the default of every scenario after this one.
        s.default_value.emplace(YAML::Clone(parent.yaml()[s.name]));
        s.optional = false;
      }
    return t;
  };
  // Written out in full in the resolved configuration, so what walls actually used is on record. A map applies
  // to every wall; a list gives blocks for named walls ({walls: [top, bottom], friction: 0}), the rest
  // inheriting from contact_law.
  if (!root.has("wall_contact_law")) root.yaml()["wall_contact_law"] = YAML::Node(YAML::NodeType::Map);
  ConfigNode wall_node = root.child("wall_contact_law");
  std::vector<std::pair<std::vector<std::string>, Params>> per_wall;
  Params pw;
  if (wall_node.is_sequence()) {
    pw = pp;
    ParamTable t = inheriting(law_node);
    t.string_list("walls", "walls these parameters apply to");
    for (size_t k = 0; k < wall_node.size(); ++k) {
      Params block = t.read(wall_node.at(k));
      per_wall.push_back({block.list("walls"), block});
    }
  } else {
    pw = inheriting(law_node).read(wall_node);
  }
  sim->contacts = law.make(pp, pw, sc.ctx_);
  // A bond set that breaks a physical bound is refused, unless it says it knows (`admissible: false`); then
  // the report carries the bounds it breaks. Walls are never bonded, so only particle and group sets count.
  std::vector<Violation> inadmissible = check_admissible(law.info, pp, sc.ctx_.thickness, "contact_law");
  for (const auto& [names, block] : per_wall) sim->contacts->set_wall_params(names, block, sc.ctx_.thickness);
  std::vector<std::pair<std::string, ConfigNode>> flaw_uses;  // closed flaws a group_contact_law block names
  if (root.has("group_contact_law")) {
    ConfigNode gl = root.child("group_contact_law");
    ParamTable t = inheriting(law_node);
    t.string_list("groups", "the groups (both particles in one of them)").optional();
    t.string_list("flaws", "the closed flaws (the contacts across one of them)").optional();
    t.choice("within", {"grain"}, "`grain`: the contacts between two discs of one Voronoi grain of voronoi_grains").optional();
    for (size_t k = 0; k < gl.size(); ++k) {
      Params block = t.read(gl.at(k));
      if (int(block.has("groups")) + int(block.has("flaws")) + int(block.has("within")) != 1)
        block.block().fail("give one of groups, flaws or within");
      if (block.has("within")) {
        sim->contacts->set_grain_params(block, sc.ctx_.thickness);
        continue;
      }
      for (Violation& v : check_admissible(law.info, block, sc.ctx_.thickness, "group_contact_law[" + std::to_string(k) + "]"))
        inadmissible.push_back(std::move(v));
      if (block.has("flaws")) {
        if (block.list("flaws").empty()) block.node("flaws").fail("name at least one closed flaw");
        for (const auto& f : block.list("flaws")) flaw_uses.emplace_back(f, block.node("flaws"));
        sim->contacts->set_flaw_params(block.list("flaws"), block, sc.ctx_.thickness);
        continue;
      }
      uint64_t mask = 0;
      for (const auto& g : block.list("groups")) mask |= sc.ctx_.group_bit(g, block.node("groups"));
      sim->contacts->set_group_params(mask, block, sc.ctx_.thickness);
    }
  }
  sim->contacts->set_inadmissible(std::move(inadmissible));
  if (root.has("packing_contact_law")) {
    ConfigNode pack_node = root.child("packing_contact_law");
    Params pack_pp = inheriting(law_node).read(pack_node);
    ConfigNode pack_wall = ConfigTree::from_yaml(YAML::Clone(pack_node.yaml()), root.source().file);
    Params pack_pw = inheriting(wall_node).read(pack_wall);
    sc.packing_contacts_ = law.make(pack_pp, pack_pw, sc.ctx_);
  }

  ConfigNode spec_node = root.child("specimen");
  const auto& packer = select(cat.packers, spec_node, "packer", "packer");
  sc.packer_ = packer.make(packer.table.read(spec_node, {"packer"}), sc.ctx_);
  check_memory(*sc.packer_, spec_node);

  ConfigNode rec_node = root.child("recorders");
  if (!rec_node.defined()) {
    YAML::Node def(YAML::NodeType::Sequence);
    YAML::Node series;
    series["kind"] = "series";
    def.push_back(series);
    root.yaml()["recorders"] = def;
    rec_node = root.child("recorders");
  }
  // A bond law always leaves its breaks in events.csv, whether or not the recorders list asks for it.
  if (sim->contacts->has_bonds()) {
    bool listed = false;
    for (size_t k = 0; k < rec_node.size(); ++k)
      listed = listed || (rec_node.at(k).is_map() && rec_node.at(k).has("kind") &&
                          rec_node.at(k).child("kind").as_string() == "events");
    if (!listed) {
      YAML::Node events;
      events["kind"] = "events";
      rec_node.yaml().push_back(events);
    }
  }
  for (size_t k = 0; k < rec_node.size(); ++k) {
    ConfigNode r = rec_node.at(k);
    const auto& e = select(cat.recorders, r, "kind", "recorder");
    sc.recorders_.push_back(e.make(e.table.read(r, {"kind"}), sc.ctx_));
  }

  const std::vector<std::string> walls = sc.packer_->wall_names();
  for (size_t k = 0; k < per_wall.size(); ++k)
    for (const auto& w : per_wall[k].first)
      if (std::find(walls.begin(), walls.end(), w) == walls.end())
        wall_node.at(k).child("walls").fail("no wall named '" + w + "' in this specimen");
  ConfigNode phases = root.child("phases");
  if (phases.size() == 0) phases.fail("a scenario needs at least one phase");
  std::vector<std::string> removed;  // walls taken away by the phases so far
  for (size_t k = 0; k < phases.size(); ++k) {
    ConfigNode pn = phases.at(k);
    Params pp_phase = phase_table().read(pn);
    Phase ph;
    ph.name = pp_phase.str("name");
    for (const Phase& earlier : sc.phases_)
      if (earlier.name == ph.name) pp_phase.node("name").fail("a second phase named '" + ph.name + "', expected each phase name once");
    if (pn.has("lua")) {
      ConfigNode ln = pn.child("lua");
      Params lp = lua_phase_table().read(ln);
      lua::ScriptSpec spec;
      const std::string& name = lp.str("script");
      spec.path = (name.starts_with("/") || sc.ctx_.scenario_dir.empty()) ? name : sc.ctx_.scenario_dir + "/" + name;
      if (!std::filesystem::is_regular_file(spec.path)) lp.node("script").fail("no such Lua script '" + spec.path + "'");
      spec.every = uint64_t(lp.integer("every"));
      spec.columns = lp.list("columns");
      if (ln.has("args")) spec.args = YAML::Clone(ln.yaml()["args"]);
      spec.unsafe = unsafe_lua;
      spec.instructions = uint64_t(lp.integer("instructions"));
      ph.script = lua::make_phase_script(spec);
      for (const auto& c : spec.columns)
        if (std::find(sc.user_columns_.begin(), sc.user_columns_.end(), c) == sc.user_columns_.end()) sc.user_columns_.push_back(c);
    }
    ph.stop = StopRule::parse(pn.child("stop"), ph.script != nullptr);
    if (pp_phase.has("local_damping")) ph.local_damping = pp_phase.num("local_damping");
    ph.fire = pp_phase.str("minimiser") == "fire";
    if (ph.fire && (!ph.stop.equilibrium || ph.stop.axial_strain || ph.stop.peak_drop || ph.script))
      pn.child("minimiser").fail("FIRE reaches a static state, its path is not physical: a phase minimised by FIRE stops at `equilibrium` "
                                 "and not at `axial_strain` or `peak_drop`, and has no Lua script");
    if (pp_phase.has("save_specimen")) ph.save_specimen = pp_phase.str("save_specimen");
    ph.zero_velocities = pp_phase.flag("zero_velocities");
    ph.escape = EscapeRule::parse(pp_phase);
    ConfigNode ms = pn.child("modifiers");
    for (size_t c = 0; c < (ms.defined() ? ms.size() : 0); ++c) {
      ConfigNode mn = ms.at(c);
      const auto& e = select(cat.modifiers, mn, "kind", "modifier");
      if (e.info.needs_bonds && !sim->contacts->has_bonds())
        mn.child("kind").fail("contact law '" + sim->contacts->law_name() + "' has no bonds, expected a bond law (" +
                              cat.contact_laws.names_if([](const auto& l) { return l.info.has_bonds; }) + ")");
      ph.modifiers.push_back(e.make(e.table.read(mn, {"kind"}), sc.ctx_));
      for (const auto& w : ph.modifiers.back()->removed_walls()) removed.push_back(w);
    }
    ConfigNode cs = pn.child("controllers");
    for (size_t c = 0; c < (cs.defined() ? cs.size() : 0); ++c) {
      ConfigNode cn = cs.at(c);
      const auto& e = select(cat.controllers, cn, "kind", "controller");
      auto ctl = e.make(e.table.read(cn, {"kind"}), sc.ctx_);
      for (const auto& w : ctl->wall_names()) {
        if (std::find(removed.begin(), removed.end(), w) != removed.end())
          cn.child("walls").fail("wall '" + w + "' was removed by a remove_walls modifier of this or an earlier phase");
        for (const auto& other : ph.controllers) {
          const auto theirs = other->wall_names();
          if (std::find(theirs.begin(), theirs.end(), w) != theirs.end())
            cn.child("walls").fail("wall '" + w + "' is already driven by the " + other->kind() +
                                   " controller of this phase, expected one controller per wall");
        }
      }
      for (const auto& w : ctl->wall_names())
        if (std::find(walls.begin(), walls.end(), w) == walls.end()) {
          std::string known;
          for (const auto& x : walls) known += (known.empty() ? "" : ", ") + x;
          cn.child("walls").fail("no wall named '" + w + "' in this specimen, expected one of: " + (known.empty() ? "(none)" : known));
        }
      ph.controllers.push_back(std::move(ctl));
    }
    sc.phases_.push_back(std::move(ph));
  }
  for (size_t k = 0; k < sc.recorders_.size(); ++k) {
    const std::string want = sc.recorders_[k]->phase_named();
    if (want.empty()) continue;
    std::string names;
    bool found = false;
    for (const Phase& ph : sc.phases_) {
      found = found || ph.name == want;
      names += (names.empty() ? "" : ", ") + ph.name;
    }
    if (!found) rec_node.at(k).child("phase").fail("no phase named '" + want + "', expected one of: " + names);
  }
  for (const auto& [name, where] : flaw_uses)
    if (std::find(sc.ctx_.closed_flaws->begin(), sc.ctx_.closed_flaws->end(), name) == sc.ctx_.closed_flaws->end())
      where.fail("no closed flaw is named '" + name + "': add a flaw modifier (kind: flaw, name: " + name + ", closed: true) to a phase");
  for (const auto& [name, where] : *sc.ctx_.group_first_use)
    if (std::find(sc.ctx_.groups_filled->begin(), sc.ctx_.groups_filled->end(), name) == sc.ctx_.groups_filled->end())
      where.fail("group '" + name + "' is never filled: add a group modifier (kind: group, name: " + name + ") to an earlier phase");
  sc.sim_ = std::move(sim);
  return sc;
}

double Scenario::memory_estimate() const { return packer_ ? rockdem::memory_estimate(*packer_) : 0.0; }

std::string Scenario::resolved_yaml() const {
  YAML::Node out = YAML::Clone(root_.yaml());
  out["rockdem_version"] = std::string(ROCKDEM_VERSION);
  // So that the resolved file, read from the run folder, still finds the scenario's files.
  std::error_code ec;
  out["scenario_folder"] = std::filesystem::absolute(ctx_.scenario_dir.empty() ? "." : ctx_.scenario_dir, ec).lexically_normal().string();
  YAML::Emitter em;
  em << out;
  return std::string("# resolved by rockdem ") + ROCKDEM_VERSION + ": every default filled in; run it to reproduce\n" +
         em.c_str() + "\n";
}

std::vector<std::string> Scenario::final_walls() const {
  std::vector<std::string> walls = packer_->wall_names();
  for (const Phase& ph : phases_)
    for (const auto& m : ph.modifiers)
      for (const auto& w : m->removed_walls()) std::erase(walls, w);
  return walls;
}

std::vector<std::string> Scenario::saved_files() const {
  std::vector<std::string> out;
  for (const Phase& ph : phases_)
    if (!ph.save_specimen.empty()) out.push_back(ph.save_specimen);
  return out;
}

RunResult Scenario::run(const RunOptions& opt) { return run_from(opt, false); }

RunResult Scenario::resume(const RunOptions& opt) { return run_from(opt, true); }

RunResult Scenario::run_from(const RunOptions& opt, bool resuming) {
  Simulation& sim = *sim_;
  RunResult result;
  RunContext rc;
  rc.user_columns = user_columns_;
  std::map<std::string, double> saved;
  const std::string checkpoint = opt.out_dir + "/checkpoint.h5";
  if (!opt.out_dir.empty()) {
    make_run_folder(opt.out_dir);
    lock_ = FolderLock(opt.out_dir);
  }
  if (resuming) {
    if (!std::filesystem::is_regular_file(checkpoint))
      throw ConfigError(checkpoint + ": no checkpoint to resume from (the run finished, or never reached one)");
    saved = read_progress(checkpoint);
    for (const auto& [k, v] : saved)
      if (k.starts_with("bytes:")) rc.resume_bytes[k.substr(6)] = uint64_t(v);
  }
  if (!opt.out_dir.empty()) {
    rc.run_dir = opt.out_dir;
    sim.log.open(rc.run_dir + "/log.txt", resuming);
    if (!resuming) write_whole(rc.run_dir + "/config.resolved.yaml", resolved_yaml());
  }
  result.run_dir = rc.run_dir;
  sim.log.line("rockdem " + std::string(ROCKDEM_VERSION) + ": scenario " + name_ + " (" + root_.source().file +
               "), seed " + std::to_string(sim.seed));
  Progress progress(!opt.quiet);
  *ctx_.specimen_cache = !opt.specimen_cache.empty() ? opt.specimen_cache : default_specimen_cache();
  sim.threads = opt.threads;
  sim.scene.group_names = *ctx_.groups;
  sim.scene.thickness = ctx_.thickness;
  for (auto& r : recorders_) r->begin(rc);
  auto finish_outputs = [&] {
    for (auto& r : recorders_) r->finish(sim);
    if (!rc.run_dir.empty()) save_state(rc.run_dir + "/run.h5", sim);
  };
  // After a failure: keep what can be kept, but the failure the user must see is the first one.
  auto finish_after_failure = [&] {
    try {
      finish_outputs();
    } catch (const std::exception& e) {
      sim.log.line("error: while saving what was recorded: " + std::string(e.what()));
    }
  };
  try {
    size_t first_phase = 0;
    PhaseProgress resume_at;
    if (resuming) {
      std::string note;
      load_state(checkpoint, sim, note);
      first_phase = size_t(saved.at("phase"));
      resume_at.start_step = uint64_t(saved.at("start_step"));
      resume_at.start_time = saved.at("start_time");
      resume_at.ref.width = saved.at("ref_width");
      resume_at.ref.height = saved.at("ref_height");
      resume_at.ref.valid = saved.at("ref_valid") != 0;
      // A checkpoint from before the interior stress has no area; 0 leaves the interior stress unmeasured (a
      // report's curve.csv from then has fewer columns, and its resume is refused when the report reads it back).
      if (saved.count("ref_interior_area")) resume_at.ref.interior_area = saved.at("ref_interior_area");
      resume_at.peak = saved.at("peak");
      std::pair<const char*, std::vector<uint32_t>*> followed[4] = {{"ref_left:", &resume_at.ref.left},
                                                                     {"ref_right:", &resume_at.ref.right},
                                                                     {"ref_bottom:", &resume_at.ref.bottom},
                                                                     {"ref_top:", &resume_at.ref.top}};
      for (auto& [prefix, list] : followed)
        for (size_t i = 0; saved.count(prefix + std::to_string(i)); ++i) list->push_back(uint32_t(saved.at(prefix + std::to_string(i))));
      // The interior reference: indices and the centres then (x, y interleaved).
      const ProgressArrays arrays = read_progress_arrays(checkpoint);
      if (arrays.count("interior") && arrays.count("interior_pos")) {
        for (double i : arrays.at("interior")) resume_at.ref.interior.push_back(uint32_t(i));
        const std::vector<double>& xy = arrays.at("interior_pos");
        for (size_t k = 0; k + 1 < xy.size(); k += 2) resume_at.ref.interior_pos.push_back(Vec2(xy[k], xy[k + 1]));
      }
      // "controller:C:I" attributes, in order (std::map sorts "10" before "2": place them by index).
      for (const auto& [k, v] : saved)
        if (k.starts_with("controller:")) {
          const size_t colon = k.find(':', 11);
          const size_t c = std::stoul(k.substr(11, colon - 11)), i = std::stoul(k.substr(colon + 1));
          if (resume_at.controller_state.size() <= c) resume_at.controller_state.resize(c + 1);
          if (resume_at.controller_state[c].size() <= i) resume_at.controller_state[c].resize(i + 1);
          resume_at.controller_state[c][i] = v;
        }
      for (size_t i = 0; saved.count("fire:" + std::to_string(i)); ++i) resume_at.fire_state.push_back(saved.at("fire:" + std::to_string(i)));
      sim.log.line("resumed from checkpoint.h5 at step " + std::to_string(sim.scene.step) + ", phase " +
                   phases_.at(first_phase).name);
      packing_contacts_.reset();
    } else if (packing_contacts_ && !packer_->runs_dynamics()) {
      sim.log.line("packing_contact_law ignored: the packer '" + packer_->describe() + "' does not move particles");
      packing_contacts_.reset();
    }
    if (packing_contacts_) std::swap(sim.contacts, packing_contacts_);
    if (!resuming) packer_->pack(sim, ctx_, &progress);
    if (packing_contacts_) {
      // The specimen's own law starts from fresh contact state; the next phase start rebuilds it.
      std::swap(sim.contacts, packing_contacts_);
      packing_contacts_.reset();
      sim.log.line("packing used the packing_contact_law overrides; contact state restarts with the scenario's law");
    }
    sim.prepare();
    if (!resuming) sim.specimen_hash = state_hash(sim.scene.particles);
    sim.log.line("specimen: " + packer_->describe() + ", " + std::to_string(sim.scene.particles.size()) +
                 " particles, " + std::to_string(sim.scene.walls.size()) + " walls, law " +
                 sim.contacts->law_name() + ", specimen hash " + sim.specimen_hash);
    for (auto& st : sim.stage_times()) st.seconds = 0;
    PhaseHooks hooks;
    for (auto& r : recorders_) hooks.recorders.push_back(r.get());
    hooks.progress = &progress;
    hooks.after = [&](const Phase& ph) {
      if (!ph.save_specimen.empty() && !rc.run_dir.empty()) {
        save_state(rc.run_dir + "/" + ph.save_specimen, sim);
        sim.log.line("phase " + ph.name + ": specimen saved to " + ph.save_specimen);
      }
    };
    hooks.checkpoint_every = rc.run_dir.empty() ? 0 : checkpoint_every_;
    hooks.checkpoint = [&](const Phase& ph, const PhaseProgress& pr) {
      std::map<std::string, double> progress_attrs{
          {"phase", double(&ph - phases_.data())}, {"start_step", double(pr.start_step)}, {"start_time", pr.start_time},
          {"ref_width", pr.ref.width}, {"ref_height", pr.ref.height}, {"ref_valid", pr.ref.valid ? 1.0 : 0.0},
          {"ref_interior_area", pr.ref.interior_area},
          {"peak", pr.peak}};
      const std::pair<const char*, const std::vector<uint32_t>*> followed[4] = {
          {"ref_left:", &pr.ref.left}, {"ref_right:", &pr.ref.right}, {"ref_bottom:", &pr.ref.bottom}, {"ref_top:", &pr.ref.top}};
      for (const auto& [prefix, list] : followed)
        for (size_t i = 0; i < list->size(); ++i) progress_attrs[prefix + std::to_string(i)] = double((*list)[i]);
      for (size_t c = 0; c < pr.controller_state.size(); ++c)
        for (size_t i = 0; i < pr.controller_state[c].size(); ++i)
          progress_attrs["controller:" + std::to_string(c) + ":" + std::to_string(i)] = pr.controller_state[c][i];
      for (size_t i = 0; i < pr.fire_state.size(); ++i) progress_attrs["fire:" + std::to_string(i)] = pr.fire_state[i];
      for (auto& r : recorders_)
        if (!r->stream_name().empty()) progress_attrs["bytes:" + r->stream_name()] = double(r->stream_bytes());
      ProgressArrays arrays{{"interior", {}}, {"interior_pos", {}}};
      for (uint32_t i : pr.ref.interior) arrays["interior"].push_back(double(i));
      for (const Vec2& x : pr.ref.interior_pos) arrays["interior_pos"].push_back(x.x()), arrays["interior_pos"].push_back(x.y());
      save_state(checkpoint, sim, progress_attrs, arrays);
    };
    const uint64_t step0 = sim.scene.step, pairs0 = sim.contacts->pair_steps();
    auto t0 = std::chrono::steady_clock::now();
    for (size_t k = first_phase; k < phases_.size(); ++k)
      result.phases.push_back(run_phase(sim, phases_[k], hooks, resuming && k == first_phase ? &resume_at : nullptr));
    result.phase_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.phase_steps = sim.scene.step - step0;
    result.pair_steps = sim.contacts->pair_steps() - pairs0;
  } catch (const SimulationError& e) {
    sim.log.line("error: " + std::string(e.what()));
    finish_after_failure();
    throw;
  } catch (const ConfigError& e) {
    // A script error: what was recorded so far and the state (a checkpoint to load) stay in the folder.
    sim.log.line("error: " + std::string(e.what()));
    finish_after_failure();
    throw;
  }
  result.particles = sim.scene.particles.size();
  result.final = measure(sim, StrainReference{});
  result.contacts = result.final.contacts;
  result.stages = sim.stage_times();
  result.script_seconds = sim.script_seconds;
  std::ostringstream os;
  os << "done: " << result.phase_steps << " steps in " << result.phase_seconds << " s; stage times:";
  for (const auto& st : result.stages) os << " " << st.name << " " << st.seconds << " s;";
  os << " neighbour builds " << sim.neighbors.builds();
  // "done" only once every output is whole: a log that says done vouches for the folder.
  try {
    finish_outputs();
  } catch (const SimulationError& e) {
    sim.log.line("error: " + std::string(e.what()));
    throw;
  }
  sim.log.line(os.str());
  // The run is complete: run.h5 holds its end, a checkpoint would only invite resuming a finished run.
  std::error_code ec;
  if (!rc.run_dir.empty()) std::filesystem::remove(checkpoint, ec);
  return result;
}

}  // namespace rockdem
