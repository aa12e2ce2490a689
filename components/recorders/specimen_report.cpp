// `specimen_report`: how homogeneous the specimen is, from the state the run ends with (for a specimen
// scenario: the saved specimen) — porosity, coordination, floaters, bonds per disc, the contact-normal fabric,
// over the whole specimen, in horizontal layers and in a grid of regions, and the stress locked in by the
// installation — to specimen.json (SI), specimen.md and specimen.svg, with a summary line in log.txt.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "components/analysis/homogeneity.hpp"
#include "components/circle_stress.hpp"
#include "framework/config.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/measure.hpp"
#include "framework/recorder.hpp"
#include "framework/registry.hpp"
#include "framework/scene.hpp"
#include "framework/simulation.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace {

struct ReportSpec {
  double gap = 0;
  int min_contacts = 3, layers = 5, columns = 3, rows = 6;
};

Json region_json(const analysis::RegionStats& r) {
  return {{"lo", {r.lo.x(), r.lo.y()}}, {"hi", {r.hi.x(), r.hi.y()}}, {"discs", r.discs}, {"porosity", r.porosity},
          {"coordination", r.coordination}, {"floater_fraction", r.floater_fraction}, {"bonds_per_disc", r.bonds_per_disc},
          {"fabric_anisotropy", r.fabric.anisotropy}, {"fabric_direction_deg", r.fabric.direction_deg}};
}

Json spread_json(const analysis::Spread& s) {
  return {{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"stddev", s.stddev}};
}

struct BodyFigures {
  size_t bodies = 0, floaters = 0;
  double porosity = 0, coordination = 0, member_contacts_per_body_contact = 0;
};

BodyFigures body_figures(const Scene& scene, const Vec2& lo, const Vec2& hi, double gap, int min_contacts) {
  BodyFigures b;
  const Particles& p = scene.particles;
  const Clumps& cl = scene.clumps;
  if (cl.empty()) return b;
  // Body k: clump k, or free disc i at index clumps + i.
  auto body = [&](size_t i) { return p.clump[i] >= 0 ? size_t(p.clump[i]) : cl.size() + i; };
  double solid = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (p.clump[i] < 0) solid += M_PI * p.radius[i] * p.radius[i], ++b.bodies;
  for (size_t c = 0; c < cl.size(); ++c) {
    solid += clump_area(p, cl, c);
    ++b.bodies;
  }
  // Inside a circle of arcs (the Brazilian disc's genesis) the specimen is the circle, not its bounding box.
  const std::optional<Circle> circle = closed_circle(scene.walls);
  const double area = circle ? M_PI * circle->radius * circle->radius : (hi.x() - lo.x()) * (hi.y() - lo.y());
  b.porosity = 1 - solid / area;
  std::vector<std::pair<size_t, size_t>> pairs;
  std::vector<int> walls_of(cl.size() + p.size(), 0);
  size_t member_contacts = 0;
  for (const auto& c : analysis::find_contacts(p.pos, p.radius, scene.walls, gap)) {
    if (c.j < 0) {
      ++walls_of[body(c.i)];
      continue;
    }
    const size_t a = body(c.i), d = body(size_t(c.j));
    if (a == d) continue;  // members of one clump
    pairs.push_back({std::min(a, d), std::max(a, d)});
    ++member_contacts;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<int> count = walls_of;
  for (const auto& [a, d] : pairs) ++count[a], ++count[d];
  size_t wall_contacts = 0;
  for (size_t k = 0; k < count.size(); ++k) {
    wall_contacts += size_t(walls_of[k]);
    const bool exists = k < cl.size() || p.clump[k - cl.size()] < 0;
    if (exists && count[k] < min_contacts) ++b.floaters;
  }
  b.coordination = double(2 * pairs.size() + wall_contacts) / double(b.bodies);
  b.member_contacts_per_body_contact = pairs.empty() ? 0 : double(member_contacts) / double(pairs.size());
  return b;
}

class SpecimenReport final : public Recorder {
 public:
  explicit SpecimenReport(ReportSpec s) : s_(s) {}
  // Everything is measured once, on the final state: nothing to record along the way.
  uint64_t interval() const override { return uint64_t(1) << 62; }
  void begin(const RunContext& ctx) override { dir_ = ctx.run_dir; }
  void record(const Simulation&, const std::string&, const Measures&) override {}

  void finish(const Simulation& sim) override {
    if (dir_.empty() || done_) return;
    done_ = true;
    const Scene& scene = sim.scene;
    const Particles& p = scene.particles;
    if (p.size() == 0) return;
    analysis::HomogeneityInput in;
    in.pos = &p.pos;
    in.radius = &p.radius;
    in.walls = scene.walls;
    in.gap = s_.gap;
    in.min_contacts = s_.min_contacts;
    in.layers = s_.layers;
    in.grid_columns = s_.columns;
    in.grid_rows = s_.rows;
    const auto [lo, hi] = specimen_bounds(scene);
    in.lo = lo;
    in.hi = hi;
    if (sim.contacts->has_bonds()) {
      const ContactStateBlock b = sim.contacts->save(false);
      const auto f = std::find(b.fields.begin(), b.fields.end(), "status");
      if (f != b.fields.end()) {
        const size_t col = size_t(f - b.fields.begin()), nf = b.fields.size();
        for (size_t c = 0; c < b.first.size(); ++c)
          if (b.values[c * nf + col] == 1) in.bonds.push_back({b.first[c], b.second[c]});
      }
    }
    const analysis::Homogeneity h = analysis::measure_homogeneity(in);
    const Measures m = measure(sim, StrainReference{});

    // With clumps the disc figures above count a clump's overlapping members each and their mutual overlaps
    // as contacts; the bodies' figures are these: porosity of the members' unions, contacts between distinct
    // bodies (two clumps touching at several member pairs count once), floaters per body.
    const BodyFigures bodies = body_figures(scene, in.lo, in.hi, s_.gap, s_.min_contacts);

    Json json;
    json["particles"] = p.size();
    if (!scene.clumps.empty()) {
      json["bodies"] = bodies.bodies;
      json["clumps"] = scene.clumps.size();
      json["body_porosity"] = bodies.porosity;
      json["body_coordination"] = bodies.coordination;
      json["body_floaters"] = bodies.floaters;
      json["member_contacts_per_body_contact"] = bodies.member_contacts_per_body_contact;
    }
    json["specimen_hash"] = state_hash(p);
    json["gap"] = s_.gap;
    json["min_contacts"] = s_.min_contacts;
    json["width"] = hi.x() - lo.x();
    json["height"] = hi.y() - lo.y();
    json["porosity"] = h.whole.porosity;
    json["coordination"] = h.whole.coordination;
    json["floaters"] = h.floaters;
    json["floater_fraction"] = double(h.floaters) / double(p.size());
    json["isolated"] = h.isolated;
    json["bonds"] = in.bonds.size();
    json["bonds_per_disc"] = h.whole.bonds_per_disc;
    json["fabric"] = {{"fxx", h.whole.fabric.fxx}, {"fyy", h.whole.fabric.fyy}, {"fxy", h.whole.fabric.fxy},
                      {"anisotropy", h.whole.fabric.anisotropy}, {"direction_deg", h.whole.fabric.direction_deg},
                      {"contacts", h.whole.fabric.contacts}};
    json["locked_in_stress"] = {{"sxx", m.sxx}, {"syy", m.syy}, {"sxy", m.sxy}, {"left", m.stress_left},
                                {"right", m.stress_right}, {"bottom", m.stress_bottom}, {"top", m.stress_top}};
    json["layer_porosity"] = spread_json(h.layer_porosity);
    json["grid_porosity"] = spread_json(h.grid_porosity);
    json["layer_coordination"] = spread_json(h.layer_coordination);
    json["grid_coordination"] = spread_json(h.grid_coordination);
    Json& layers = json["layers"] = Json::array();
    for (const auto& r : h.layers) layers.push_back(region_json(r));
    json["grid_columns"] = h.grid_columns;
    json["grid_rows"] = h.grid_rows;
    Json& grid = json["grid"] = Json::array();
    for (const auto& r : h.grid) grid.push_back(region_json(r));
    std::ostringstream md;
    md << std::setprecision(4);
    md << "# Specimen\n\n" << p.size() << " discs in " << 1e3 * (hi.x() - lo.x()) << " × " << 1e3 * (hi.y() - lo.y())
       << " mm. A contact: surface gap below " << s_.gap << " m (0: touching); a floater: fewer than " << s_.min_contacts
       << " contacts, a wall contact counted.\n\n| measure | whole | layers: min – max (sd) | grid: min – max (sd) |\n|---|---|---|---|\n"
       << "| porosity | " << h.whole.porosity << " | " << h.layer_porosity.min << " – " << h.layer_porosity.max << " ("
       << h.layer_porosity.stddev << ") | " << h.grid_porosity.min << " – " << h.grid_porosity.max << " (" << h.grid_porosity.stddev << ") |\n"
       << "| coordination (particle contacts per disc) | " << h.whole.coordination << " | " << h.layer_coordination.min << " – "
       << h.layer_coordination.max << " (" << h.layer_coordination.stddev << ") | " << h.grid_coordination.min << " – "
       << h.grid_coordination.max << " (" << h.grid_coordination.stddev << ") |\n\n"
       << "Floaters: " << h.floaters << " (" << 100.0 * double(h.floaters) / double(p.size()) << " %), of which " << h.isolated
       << " touch nothing. Bonds: " << in.bonds.size() << " (" << h.whole.bonds_per_disc << " per disc). Contact-normal fabric: anisotropy "
       << h.whole.fabric.anisotropy << ", principal direction " << h.whole.fabric.direction_deg << "°.\n\n"
       << "Locked-in stress (compression positive): from contacts σxx " << m.sxx / 1e6 << ", σyy " << m.syy / 1e6 << ", σxy "
       << m.sxy / 1e6 << " MPa; walls left " << m.stress_left / 1e6 << ", right " << m.stress_right / 1e6 << ", bottom "
       << m.stress_bottom / 1e6 << ", top " << m.stress_top / 1e6 << " MPa.\n\n"
       << "## Layers, bottom to top\n\n| layer | discs | porosity | coordination | floaters | bonds per disc | fabric anisotropy | direction [°] |\n|---|---|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < h.layers.size(); ++k) {
      const auto& r = h.layers[k];
      md << "| " << k + 1 << " | " << r.discs << " | " << r.porosity << " | " << r.coordination << " | " << r.floater_fraction << " | "
         << r.bonds_per_disc << " | " << r.fabric.anisotropy << " | " << r.fabric.direction_deg << " |\n";
    }
    md << "\n## Grid of " << h.grid_columns << " × " << h.grid_rows << " regions: porosity (rows from the top)\n\n|";
    for (int c = 0; c < h.grid_columns; ++c) md << " column " << c + 1 << " |";
    md << "\n|";
    for (int c = 0; c < h.grid_columns; ++c) md << "---|";
    md << "\n";
    for (int r = h.grid_rows - 1; r >= 0; --r) {
      md << "|";
      for (int c = 0; c < h.grid_columns; ++c) md << " " << h.grid[size_t(r * h.grid_columns + c)].porosity << " |";
      md << "\n";
    }
    if (!scene.clumps.empty())
      md << "\n## Bodies\n\n" << bodies.bodies << " bodies (" << scene.clumps.size() << " rigid clumps of " << p.size()
         << " member discs in all): porosity " << bodies.porosity << " (of the members' unions), coordination "
         << bodies.coordination << " (contacts with other bodies and walls per body), floaters " << bodies.floaters
         << " (bodies with fewer than " << s_.min_contacts << " such contacts), " << bodies.member_contacts_per_body_contact
         << " member contacts per contact between two bodies. The tables above count member discs.\n";
    md << "\n![discs by contact count, porosity and coordination by layer](specimen.svg)\n";
    write_json(dir_ + "/specimen.json", json);
    write_whole(dir_ + "/specimen.md", md.str());
    write_whole(dir_ + "/specimen.svg", picture(p, in, h, lo, hi));

    std::ostringstream line;
    line << std::setprecision(4);
    if (!scene.clumps.empty())
      line << "specimen_report: " << bodies.bodies << " bodies, porosity " << bodies.porosity << ", coordination "
           << bodies.coordination << ", floaters " << bodies.floaters << " of " << bodies.bodies << " bodies; member discs: ";
    else
      line << "specimen_report: ";
    line << "porosity " << h.whole.porosity << " (layers " << h.layer_porosity.min << "–"
         << h.layer_porosity.max << "), coordination " << h.whole.coordination << ", floaters " << h.floaters << " of " << p.size()
         << ", bonds per disc " << h.whole.bonds_per_disc << ", fabric anisotropy " << h.whole.fabric.anisotropy
         << ", locked-in stress σxx " << m.sxx << " σyy " << m.syy << " Pa";
    // The recorder interface hands over a const run; its log is the one place a run's summary goes.
    const_cast<Simulation&>(sim).log.line(line.str());
  }

 private:
  // Left: the discs, floaters in red and isolated discs in black; right: porosity and coordination by layer.
  std::string picture(const Particles& p, const analysis::HomogeneityInput& in, const analysis::Homogeneity& h, const Vec2& lo,
                      const Vec2& hi) const {
    const auto counts = analysis::contact_counts(p.size(), analysis::find_contacts(p.pos, p.radius, in.walls, s_.gap));
    const double mh = 560, scale = mh / (hi.y() - lo.y()), mw = scale * (hi.x() - lo.x());
    const double chart_w = 360, width = mw + 40 + chart_w + 20, height = mh + 40;
    std::ostringstream o;
    o << std::setprecision(6) << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n<rect x='20' y='20' width='" << mw
      << "' height='" << mh << "' fill='none' stroke='#444'/>\n";
    for (size_t i = 0; i < p.size(); ++i) {
      const char* fill = counts[i] == 0 ? "#000000" : counts[i] < s_.min_contacts ? "#d62728" : "#9ecae1";
      o << "<circle cx='" << 20 + scale * (p.pos[i].x() - lo.x()) << "' cy='" << 20 + scale * (hi.y() - p.pos[i].y()) << "' r='"
        << scale * p.radius[i] << "' fill='" << fill << "' stroke='#555' stroke-width='0.3'/>\n";
    }
    svg::Chart c;
    c.title = "by layer (red discs: floaters)";
    c.x_label = "height of the layer's centre [mm]";
    c.y_label = "porosity [-]";
    c.y2_label = "coordination [-]";
    svg::Line por{"porosity", {}, {}, true}, coord{"coordination", {}, {}, true};
    for (const auto& r : h.layers) {
      const double y = 1e3 * 0.5 * (r.lo.y() + r.hi.y());
      por.x.push_back(y), por.y.push_back(r.porosity);
      coord.x.push_back(y), coord.y.push_back(r.coordination);
    }
    c.lines.push_back(por);
    c.right.push_back(coord);
    o << svg::draw(c, mw + 40, 20, chart_w, mh * 0.6) << "</svg>\n";
    return o.str();
  }

  ReportSpec s_;
  std::string dir_;
  bool done_ = false;
};

}  // namespace

void register_specimen_report(Catalog& c) {
  ParamTable t;
  t.number("gap", units::length, "contact criterion: surface gap below this (0: touching or overlapping); give the bond installer's gap").def(0.0).min(0);
  t.integer("min_contacts", "a disc with fewer contacts (a wall contact counts) is a floater").def(int64_t(3)).min(1);
  t.integer("layers", "horizontal layers the specimen is measured in").def(int64_t(5)).min(1).max(1000);
  t.integer("columns", "columns of the grid of regions").def(int64_t(3)).min(1).max(1000);
  t.integer("rows", "rows of the grid of regions").def(int64_t(6)).min(1).max(1000);
  c.recorders.add({"specimen_report", "homogeneity of the final specimen: porosity, coordination, floaters, bonds, fabric, by layer and region", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     ReportSpec s;
                     s.gap = p.num("gap");
                     s.min_contacts = int(p.integer("min_contacts"));
                     s.layers = int(p.integer("layers"));
                     s.columns = int(p.integer("columns"));
                     s.rows = int(p.integer("rows"));
                     return std::make_unique<SpecimenReport>(s);
                   }});
}

}  // namespace rockdem
