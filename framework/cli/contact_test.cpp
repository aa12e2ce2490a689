#include "framework/cli/contact_test.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/scenario.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

ParamTable contact_test_table() {
  ParamTable t;
  t.number("radius", units::length, "radius of both discs (or give radius_i and radius_j)").optional().above(0);
  t.number("radius_i", units::length, "radius of the disc held still").optional().above(0);
  t.number("radius_j", units::length, "radius of the driven disc").optional().above(0);
  t.number("gap", units::length, "initial gap between the discs (negative: overlap)").def(0.0);
  t.boolean("bond", "bond the pair before the path starts (bond laws)").def(true);
  t.number("timestep", units::time, "time step (default: automatic); the path is kinematic, so it only scales rates").optional().above(0);
  t.number("force_tolerance", units::none, "a normal-force target is reached within this fraction").def(1e-6).above(0);
  t.block_list("path", "the legs, in order (table contact_test.path)");
  t.block("family", "repeat the path for several normal forces: {normal_force: [F1, F2, ...]}").optional();
  return t;
}

ParamTable contact_leg_table() {
  ParamTable t;
  t.number("normal", units::length, "normal displacement over the leg, opening positive").def(0.0);
  t.number("shear", units::length, "shear displacement of the driven disc over the leg").def(0.0);
  t.number("rotation", units::angle, "relative rotation over the leg (the discs turn in opposite senses)").def(0.0);
  t.integer("steps", "steps of the leg").optional().min(1);
  t.number("normal_force", units::force, "reach this normal force (compression positive) and hold it").optional();
  t.boolean("until_break", "end the leg when the bond breaks").def(false);
  return t;
}

namespace {

// Drives the second disc: each step sets the velocities that apply the next increment of the current leg.
class LegDriver final : public Controller {
 public:
  const ContactLeg* leg = nullptr;
  std::optional<double> hold;  // normal force held by the servo
  double k_est = 1;
  const ContactModel* model = nullptr;
  double un = 0, us = 0, theta = 0;             // applied so far
  double un_force = 0, us_force = 0, th_force = 0;  // what the forces of this step have seen

  void begin(Scene&) override {}
  void end(Scene&) override {}
  std::string describe() const override { return "contact-test driver"; }
  std::string kind() const override { return "contact_test"; }
  void apply(Scene& scene) override {
    Particles& p = scene.particles;
    un_force = un, us_force = us, th_force = theta;
    const double steps = leg->steps ? double(leg->steps) : 1.0;
    double dn = leg->normal / steps, ds = leg->shear / steps, dth = leg->rotation / steps;
    const bool present = model->probe().pair_count() > 0;
    // A tensile force cannot be held once the bond has broken: the servo lets go.
    if (hold && *hold < 0 && (!present || model->probe().pair_status(0) == broken)) hold.reset();
    if (hold) {
      // Proportional servo on the measured normal force; at most a thousandth of a radius per step.
      const double fn = present ? model->probe().pair_force(0).fn : 0.0;
      dn = -0.5 * (*hold - fn) / k_est;
      const double limit = 1e-3 * std::min(p.radius[0], p.radius[1]);
      dn = std::clamp(dn, -limit, limit);
    }
    const Vec2 d = p.pos[1] - p.pos[0];
    const Vec2 n = d / d.norm(), s = perp(n);
    const double dt = scene.dt;
    // Opposite rotations give pure rolling for equal radii; the slip they cause for unequal radii is taken
    // back by the translation, so a rotation leg imposes no shear.
    const double slip_from_rotation = 0.5 * dth * (p.radius[0] - p.radius[1]);
    p.vel[0].setZero();
    p.vel[1] = (dn * n + (ds - slip_from_rotation) * s) / dt;
    p.omega[0] = -0.5 * dth / dt;
    p.omega[1] = 0.5 * dth / dt;
    un += dn, us += ds, theta += dth;
  }
};

}  // namespace

ContactTest ContactTest::build(ConfigNode root) {
  ContactTest ct;
  ct.root_ = root;
  if (!root.has("contact_test") && root.has("phases"))
    root.child("phases").fail("this file is a scenario, not a contact test: run it with `rockdem run`");
  ParamTable top = common_top_table();
  top.block("contact_test", "the two discs and the path");
  Params tp = top.read(root);
  ct.name_ = tp.has("name") ? tp.str("name") : std::filesystem::path(root.source().file).stem().string();
  ct.ctx_.seed = uint64_t(tp.integer("seed"));
  ct.ctx_.thickness = tp.num("thickness");
  Params mat = material_table().read(root.child("material"));
  ct.ctx_.material.density = mat.num("density");
  ct.ctx_.material.mass_model = mat.str("mass_model") == "sphere" ? MassModel::sphere : MassModel::disc;

  ConfigNode law_node = root.child("contact_law");
  if (!law_node.is_map()) law_node.fail("expected a map with 'name' naming the contact law");
  ConfigNode sel = law_node.child("name");
  const auto& reg = Catalog::get().contact_laws;
  ct.law_ = reg.find(sel.as_string());
  if (!ct.law_) sel.fail("unknown contact law '" + sel.as_string() + "', expected one of: " + reg.names());
  ct.law_params_ = ct.law_->table.read(law_node, {"name"});
  check_admissible(ct.law_->info, ct.law_params_, ct.ctx_.thickness, "contact_law");
  // Built once here so that parameter errors surface before anything runs.
  ct.law_->make(ct.law_params_, ct.law_params_, ct.ctx_);

  ConfigNode tn = root.child("contact_test");
  Params p = contact_test_table().read(tn);
  if (p.has("radius") == (p.has("radius_i") || p.has("radius_j")))
    tn.fail("give radius, or both radius_i and radius_j");
  ct.ri_ = p.has("radius") ? p.num("radius") : p.num("radius_i");
  ct.rj_ = p.has("radius") ? p.num("radius") : p.num("radius_j");
  ct.initial_gap_ = p.num("gap");
  ct.bond_ = p.flag("bond");
  ct.dt_ = p.has("timestep") ? p.num("timestep") : 0;
  ct.force_tolerance_ = p.num("force_tolerance");
  ConfigNode path = tn.child("path");
  if (path.size() == 0) path.fail("the path needs at least one leg");
  for (size_t k = 0; k < path.size(); ++k) {
    ConfigNode ln = path.at(k);
    Params lp = contact_leg_table().read(ln);
    ContactLeg leg;
    leg.normal = lp.num("normal");
    leg.shear = lp.num("shear");
    leg.rotation = lp.num("rotation");
    leg.until_break = lp.flag("until_break");
    if (lp.has("steps")) leg.steps = uint64_t(lp.integer("steps"));
    if (lp.has("normal_force")) leg.normal_force = lp.num("normal_force");
    if (leg.normal_force && leg.normal != 0) ln.fail("a leg gives either normal (displacement) or normal_force");
    if (!leg.normal_force && leg.steps == 0) ln.fail("a displacement leg needs steps");
    if (leg.normal_force && leg.steps == 0 && (leg.shear != 0 || leg.rotation != 0))
      ln.fail("a leg that shears or rotates needs steps");
    ct.legs_.push_back(leg);
  }
  if (tn.has("family")) {
    ConfigNode fam = tn.child("family");
    ConfigNode forces = fam.child("normal_force");
    for (const auto& key : fam.keys())
      if (key != "normal_force") fam.child(key).fail("unknown key, expected normal_force");
    if (!forces.is_sequence() || forces.size() == 0) forces.fail("expected a list of normal forces");
    for (size_t k = 0; k < forces.size(); ++k) ct.family_.push_back(forces.at(k).as_number(units::force));
    bool has_target = false;
    for (const auto& l : ct.legs_) has_target = has_target || l.normal_force.has_value();
    if (!has_target) fam.fail("a family of normal forces needs a leg with normal_force to vary");
  }
  return ct;
}

ContactRun ContactTest::run_one(const std::vector<ContactLeg>& legs, const std::string& label) const {
  Simulation sim;
  sim.contacts = law_->make(law_params_, law_params_, ctx_);
  sim.scene.thickness = ctx_.thickness;
  Particles& p = sim.scene.particles;
  p.add(Vec2(0, 0), ri_);
  p.add(Vec2(ri_ + rj_ + initial_gap_, 0), rj_);
  assign_masses(p, ctx_.material, ctx_.thickness);
  p.fixed[0] = p.fixed[1] = fix_x | fix_y | fix_rotation;
  sim.scene.local_damping = 0;
  sim.fixed_dt = dt_;
  sim.skin_setting = std::max(0.5 * std::min(ri_, rj_), 2 * std::abs(initial_gap_));
  sim.prepare();
  sim.begin_phase();
  if (sim.contacts->probe().pair_count() != 1) throw ConfigError(root_.source().file + ": contact_test.gap: the discs are too far apart to interact");
  if (bond_ && sim.contacts->has_bonds()) {
    Random rng(ctx_.seed);
    BondSelection sel;
    sel.gap = std::max(0.0, initial_gap_) + 1e-12 * (ri_ + rj_);
    sim.contacts->install_bonds(sim.scene, sel, rng);
  }
  LegDriver drv;
  drv.model = sim.contacts.get();
  drv.k_est = sim.contacts->probe().pair_normal_stiffness(sim.scene, 0);
  ContactRun run;
  run.label = label;
  std::vector<Controller*> ctl{&drv};
  for (size_t li = 0; li < legs.size(); ++li) {
    const ContactLeg& leg = legs[li];
    drv.leg = &leg;
    if (leg.normal_force) drv.hold = leg.normal_force;
    else if (leg.normal != 0) drv.hold.reset();
    const uint64_t limit = leg.steps ? leg.steps : 1'000'000;
    for (uint64_t n = 0; n < limit; ++n) {
      sim.step(ctl);
      // Loads on the held disc: shear force and moment are positive for a positive driven displacement.
      const bool present = sim.contacts->probe().pair_count() > 0;
      const ContactForce f = present ? sim.contacts->probe().pair_force(0) : ContactForce{};
      run.samples.push_back({li, sim.scene.step, drv.un_force, drv.us_force, drv.th_force, f.fn, 0.0 - f.fs, 0.0 - f.moment,
                             present ? sim.contacts->probe().pair_status(0) : int(unbonded)});
      if (!run.broke && !sim.events.empty()) {
        run.broke = true;
        run.event = sim.events.front();
        run.event.fs = 0.0 - run.event.fs;  // on the held disc, like the samples (0.0 − x: no −0)
        run.event.moment = 0.0 - run.event.moment;
        run.break_sample = run.samples.size() - 1;
        if (leg.until_break) break;
      }
      // A pure force leg ends when the target is reached.
      if (leg.normal_force && leg.steps == 0 && drv.hold &&
          std::abs(f.fn - *leg.normal_force) <= force_tolerance_ * std::max(std::abs(*leg.normal_force), 1e-30))
        break;
    }
  }
  return run;
}

std::vector<ContactRun> ContactTest::run() const {
  std::vector<ContactRun> runs;
  if (family_.empty()) {
    runs.push_back(run_one(legs_, name_));
    return runs;
  }
  for (double f : family_) {
    std::vector<ContactLeg> legs = legs_;
    for (auto& l : legs)
      if (l.normal_force) {
        l.normal_force = f;
        break;
      }
    std::ostringstream label;
    label << "Fn=" << f << " N";
    runs.push_back(run_one(legs, label.str()));
  }
  return runs;
}

void ContactTest::write(const std::string& dir, const std::vector<ContactRun>& runs) const {
  make_run_folder(dir);
  auto whole = [&](const std::string& name, const std::string& text) { write_whole(dir + "/" + name, text); };
  std::ostringstream csv, events;
  csv << std::setprecision(10) << "run,leg,step,normal_displacement[m],shear_displacement[m],rotation[rad],"
      << "normal_force[N],shear_force[N],moment[N*m],status\n";
  events << std::setprecision(10) << "run,step,mode,normal_force[N],shear_force[N],moment[N*m]\n";
  Json summary;
  summary["test"] = name_;
  summary["law"] = law_->name;
  Json& summary_runs = summary["runs"] = Json::array();
  svg::Chart cn{"normal force", "normal displacement, opening positive [m]", "normal force, compression positive [N]", {}};
  svg::Chart cs{"shear force", "shear displacement [m]", "shear force [N]", {}};
  svg::Chart cm{"moment", "relative rotation [rad]", "moment [N*m]", {}};
  svg::Chart env{"strength at break against normal force", "normal force at break [N]", "|shear force| at break [N]", {}};
  svg::Line env_pts{"shear strength", {}, {}, true};
  svg::Chart env_m{"rolling strength at break against normal force", "normal force at break [N]", "|moment| at break [N*m]", {}};
  svg::Line env_m_pts{"rolling strength", {}, {}, true};
  for (size_t r = 0; r < runs.size(); ++r) {
    const ContactRun& run = runs[r];
    svg::Line ln{run.label, {}, {}}, ls{run.label, {}, {}}, lm{run.label, {}, {}};
    for (const auto& s : run.samples) {
      csv << '"' << run.label << "\"," << s.leg << ',' << s.step << ',' << s.un << ',' << s.us << ',' << s.theta << ','
          << s.fn << ',' << s.fs << ',' << s.m << ',' << s.status << '\n';
      ln.x.push_back(s.un), ln.y.push_back(s.fn);
      ls.x.push_back(s.us), ls.y.push_back(s.fs);
      lm.x.push_back(s.theta), lm.y.push_back(s.m);
    }
    cn.lines.push_back(ln), cs.lines.push_back(ls), cm.lines.push_back(lm);
    Json& js = summary_runs.emplace_back(Json{{"run", run.label}, {"broke", run.broke}});
    if (run.broke) {
      const ContactSample& b = run.samples[run.break_sample];
      events << '"' << run.label << "\"," << run.event.step << ',' << break_mode_name(run.event.mode) << ','
             << run.event.fn << ',' << run.event.fs << ',' << run.event.moment << '\n';
      js["step"] = run.event.step;
      js["mode"] = break_mode_name(run.event.mode);
      js["normal_force"] = run.event.fn;
      js["shear_force"] = run.event.fs;
      js["moment"] = run.event.moment;
      js["normal_displacement"] = b.un;
      js["shear_displacement"] = b.us;
      js["rotation"] = b.theta;
      env_pts.x.push_back(run.event.fn);
      env_pts.y.push_back(std::abs(run.event.fs));
      env_m_pts.x.push_back(run.event.fn);
      env_m_pts.y.push_back(std::abs(run.event.moment));
    }
  }
  // Break points on the curves, marked.
  svg::Line bn{"break", {}, {}, true}, bs{"break", {}, {}, true}, bm{"break", {}, {}, true};
  for (const auto& run : runs)
    if (run.broke) {
      const ContactSample& b = run.samples[run.break_sample];
      bn.x.push_back(b.un), bn.y.push_back(run.event.fn);
      bs.x.push_back(b.us), bs.y.push_back(run.event.fs);
      bm.x.push_back(b.theta), bm.y.push_back(run.event.moment);
    }
  cn.lines.push_back(bn), cs.lines.push_back(bs), cm.lines.push_back(bm);
  std::vector<svg::Chart> charts{cn, cs, cm};
  if (runs.size() > 1) {
    bool moments = false, shears = false;
    for (double m : env_m_pts.y) moments = moments || m > 0;
    for (double f : env_pts.y) shears = shears || f > 0;
    env.lines.push_back(env_pts);
    env_m.lines.push_back(env_m_pts);
    if (shears || !moments) charts.push_back(env);
    if (moments) charts.push_back(env_m);
  }
  whole("contact.csv", csv.str());
  whole("events.csv", events.str());
  write_json(dir + "/summary.json", summary);
  whole("contact.svg", svg::document(charts));
}

}  // namespace rockdem
