#include "components/recorders/crack_section.hpp"
#include "components/recorders/outline.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>

#include "components/analysis/report_keys.hpp"
#include "framework/csv.hpp"
#include "framework/file_io.hpp"

namespace rockdem {

namespace {

namespace key = report_keys;

// The curve's stress at time t, linear between its points (the break log is finer than the curve).
double stress_at(const std::vector<double>& time, const std::vector<double>& stress, double t) {
  if (time.empty()) return 0;
  auto it = std::lower_bound(time.begin(), time.end(), t);
  if (it == time.begin()) return stress.front();
  if (it == time.end()) return stress.back();
  const size_t k = size_t(it - time.begin());
  const double w = (t - time[k - 1]) / std::max(time[k] - time[k - 1], 1e-300);
  return stress[k - 1] + w * (stress[k] - stress[k - 1]);
}

// A crack map: the discs (at `xy`, a stored frame, or their final positions), the specimen's outline, the flaws, each
// micro-crack across its contact point at its break (blue opening, red shear), the macro-cracks' paths numbered with
// their type, and a scale bar. Breaks after `until` (time) are left out, so that maps at the marked stresses show the
// cracks in sequence.
std::string crack_map(const Simulation& sim, const std::vector<analysis::MicroCrack>& micro,
                      const std::vector<double>& micro_time, const analysis::CrackReport& rep, double until,
                      const std::string& title, const std::vector<float>* xy = nullptr) {
  Particles moved;
  if (xy) {
    moved = sim.scene.particles;
    for (size_t i = 0; i < moved.size(); ++i) moved.pos[i] = Vec2((*xy)[2 * i], (*xy)[2 * i + 1]);
  }
  const Particles& p = xy ? moved : sim.scene.particles;
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i] == (fix_x | fix_y | fix_rotation)) continue;  // frozen outside the box: not the specimen
    lo = lo.cwiseMin(Vec2(p.pos[i].array() - p.radius[i]));
    hi = hi.cwiseMax(Vec2(p.pos[i].array() + p.radius[i]));
  }
  const double width = 480, scale = width / std::max(hi.x() - lo.x(), 1e-300), height = (hi.y() - lo.y()) * scale;
  auto X = [&](double x) { return (x - lo.x()) * scale; };
  auto Y = [&](double y) { return 30 + height - (y - lo.y()) * scale; };
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width + 20 << "' height='" << height + 110
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n<text x='10' y='18' font-size='13'>"
    << title << "</text>\n<g fill='none' stroke='#ccc' stroke-width='0.5'>\n";
  for (size_t i = 0; i < p.size(); ++i)
    o << "<circle cx='" << X(p.pos[i].x()) << "' cy='" << Y(p.pos[i].y()) << "' r='" << p.radius[i] * scale << "'/>\n";
  o << "</g>\n<polygon fill='none' stroke='#444' stroke-width='1' points='";
  for (const Vec2& q : specimen_outline(p)) o << X(q.x()) << "," << Y(q.y()) << " ";
  o << "'/>\n";
  for (const Flaw& f : sim.scene.flaws) {
    const Vec2 a = f.tip(0), b = f.tip(1);
    o << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x()) << "' y2='" << Y(b.y()) << "' stroke='#555' "
      << (f.closed ? "stroke-width='2' stroke-dasharray='6 3'" : "stroke-opacity='0.35' stroke-linecap='round' stroke-width='" +
                                                                     std::to_string(std::max(2.0, f.aperture * scale)) + "'")
      << "/>\n";
  }
  o << "<g stroke-width='2'>\n";
  for (size_t k = 0; k < micro.size(); ++k) {
    if (micro_time[k] > until) continue;
    const analysis::MicroCrack& m = micro[k];
    const Vec2 t = perp(m.normal) * 0.5 * m.size, a = m.point - t, b = m.point + t;
    o << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x()) << "' y2='" << Y(b.y()) << "' stroke='"
      << (analysis::is_tensile(m) ? "#1f77b4" : "#d62728") << "' stroke-opacity='" << (rep.crack_of[k] ? 1.0 : 0.45) << "'/>\n";
  }
  o << "</g>\n<g font-size='11' fill='#000'>\n";
  for (const analysis::Crack& c : rep.cracks) {
    if (micro_time[c.members.front()] > until) continue;
    o << "<text x='" << X(c.start_point.x()) + 4 << "' y='" << Y(c.start_point.y()) - 4 << "'>" << c.id << " " << c.type << "</text>\n";
  }
  const double bar_length = scale_bar_length(hi.x() - lo.x()), bar = bar_length * scale;
  o << "</g>\n<line x1='10' y1='" << height + 50 << "' x2='" << 10 + bar << "' y2='" << height + 50
    << "' stroke='#000' stroke-width='3'/>\n<text x='10' y='" << height + 66 << "' font-size='11'>" << scale_bar_label(bar_length) << "</text>\n"
    << "<text x='" << 30 + bar << "' y='" << height + 54 << "' font-size='11'><tspan fill='#1f77b4'>opening</tspan> / "
    << "<tspan fill='#d62728'>shear</tspan> micro-cracks</text>\n<text x='" << 30 + bar << "' y='" << height + 68
    << "' font-size='11'>faint: in no macro-crack; grey band: flaw</text>\n</svg>\n";
  return o.str();
}

std::string join_flaws(const std::vector<int>& idx, const std::vector<Flaw>& flaws) {
  std::string s;
  for (int k : idx) s += (s.empty() ? "" : ";") + flaws[size_t(k)].name;
  return s;
}

}  // namespace

void add_crack_params(ParamTable& t) {
  t.number("crack_link", units::none, "micro-cracks closer than this many mean disc diameters join one macro-crack (sharing a disc always does)").def(1.5).min(0);
  t.number("crack_tip_radius", units::none, "a crack that starts within this many mean disc diameters of a flaw tip's round end (and no further back along the slot) started at the tip").def(3.0).above(0);
  t.integer("crack_min_size", "micro-cracks a macro-crack needs (smaller clusters are counted, not classified)").def(int64_t(5)).min(1);
}

CrackSettings read_crack_settings(const Params& p) {
  CrackSettings s;
  s.link_diameters = p.num("crack_link");
  s.tip_radius_diameters = p.num("crack_tip_radius");
  s.min_size = size_t(p.integer("crack_min_size"));
  return s;
}

void crack_section(Json& json, std::ostringstream& md, const Simulation& sim, const CrackInputs& in, const CrackSettings& s) {
  const Particles& p = sim.scene.particles;
  const std::vector<Flaw>& flaws = sim.scene.flaws;
  const BreakCounts by_mode = count_breaks(sim.events, in.first_event);
  Json broken = Json::object();
  md << "\n| bond breaks | count |\n|---|---|\n";
  for (size_t k = 1; k < break_modes.size(); ++k) {
    broken[break_modes[k].name] = by_mode[k];
    md << "| " << break_modes[k].name << " | " << by_mode[k] << " |\n";
  }
  json[key::bonds_broken] = broken;
  std::vector<analysis::MicroCrack> micro;
  std::vector<double> micro_time;
  for (size_t k = in.first_event; k < sim.events.size(); ++k) {
    const BondEvent& e = sim.events[k];
    analysis::MicroCrack m;
    m.step = e.step;
    m.stress = stress_at(*in.time, *in.stress, e.time);
    m.i = e.i, m.j = e.j, m.point = e.point, m.normal = e.normal, m.mode = e.mode;
    m.size = 2 * std::min(p.radius[e.i], p.radius[e.j]);
    m.normal_force = e.fn;
    micro.push_back(m);
    micro_time.push_back(e.time);
  }
  const analysis::CrackOptions opt = analysis::crack_options_in_diameters(in.mean_diameter, s.link_diameters, s.tip_radius_diameters,
                                                                          s.touch_diameters, s.min_size);
  const analysis::CrackReport rep = analysis::analyse_cracks(micro, flaws, opt);

  std::vector<std::pair<uint32_t, uint32_t>> intact;
  std::vector<double> area(p.size());
  for (size_t i = 0; i < p.size(); ++i) area[i] = M_PI * p.radius[i] * p.radius[i];
  const ContactProbe& probe = sim.contacts->probe();
  for (size_t c = 0; c < probe.pair_count(); ++c)
    if (probe.pair_status(c) == bonded) intact.push_back(probe.pair_particles(c));
  // A rigid clump is never split: its members are joined as if bonded, and its area (the members' union,
  // overlaps once) is counted on its first member.
  const Clumps& cl = sim.scene.clumps;
  for (size_t c = 0; c < cl.size(); ++c) {
    for (uint32_t k = cl.first[c]; k < cl.first[c + 1]; ++k) {
      area[cl.members[k]] = 0;
      if (k > cl.first[c]) intact.push_back({cl.members[k - 1], cl.members[k]});
    }
    area[cl.members[cl.first[c]]] = clump_area(p, cl, c);
  }
  const std::vector<analysis::Fragment> frags = analysis::fragments(p.size(), intact, area);
  double total_area = 0;
  for (double a : area) total_area += a;

  // The tables.
  CsvWriter csv;
  csv.open(in.dir + "/cracks.csv", {"id", "start_step", "start_stress[Pa]", "start_x[m]", "start_y[m]", "micro_cracks",
                                    "length[m]", "orientation[deg]", "angle_to_loading[deg]", "tensile_share", "mode",
                                    "origin", "origin_flaw", "type", "flaws_touched", "path[x y;…, m]"});
  csv.row() << std::setprecision(8);
  for (const analysis::Crack& c : rep.cracks) {
    csv.row() << c.id << ',' << c.start_step << ',' << c.start_stress << ',' << c.start_point.x() << ',' << c.start_point.y()
              << ',' << c.members.size() << ',' << c.length << ',' << c.orientation << ',' << c.angle_to_loading << ','
              << c.tensile_share << ',' << c.mode << ',' << c.origin << ','
              << (c.origin_flaw >= 0 ? flaws[size_t(c.origin_flaw)].name : "") << ',' << c.type << ','
              << join_flaws(c.flaws_touched, flaws) << ',';
    for (size_t k = 0; k < c.path.size(); ++k) csv.row() << (k ? ";" : "") << c.path[k].x() << ' ' << c.path[k].y();
    csv.row() << '\n';
  }
  csv.finish();
  CsvWriter fcsv;
  fcsv.open(in.dir + "/fragments.csv", {"rank", "discs", "area[m2]", "area_share"});
  fcsv.row() << std::setprecision(8);
  for (size_t k = 0; k < frags.size(); ++k)
    fcsv.row() << k + 1 << ',' << frags[k].discs << ',' << frags[k].area << ',' << frags[k].area / total_area << '\n';
  fcsv.finish();

  // report.json.
  // Built apart and moved in: json is an ordered map on a vector, so a reference into it dies with the next key.
  Json fl = Json::array(), pairs = Json::array();
  for (const Flaw& f : flaws)
    fl.push_back({{"name", f.name}, {"closed", f.closed}, {"centre_x", f.centre.x()}, {"centre_y", f.centre.y()},
                  {"length", f.length}, {"aperture", f.aperture}, {"angle_deg", f.angle * 180 / M_PI}});
  for (size_t a = 0; a < flaws.size(); ++a)
    for (size_t b = a + 1; b < flaws.size(); ++b) {
      const FlawPairGeometry g = flaw_pair_geometry(flaws[a], flaws[b]);
      pairs.push_back({{"flaws", {flaws[a].name, flaws[b].name}}, {"ligament", g.ligament},
                       {"bridging_angle_deg", g.bridging_angle}, {"overlap", g.overlap}, {"spacing", g.spacing}});
    }
  json[key::flaws] = fl;
  json[key::flaw_pairs] = pairs;
  json[key::macro_cracks] = rep.cracks.size();
  json[key::micro_crack_clusters] = rep.clusters;
  std::map<std::string, size_t> by_type;
  for (const analysis::Crack& c : rep.cracks) ++by_type[c.type];
  json[key::crack_types] = by_type;
  // The first crack at a flaw when there are flaws (the initiation the flaw literature means), else the first.
  const analysis::Crack* first = nullptr;
  for (const analysis::Crack& c : rep.cracks)
    if (!first && (flaws.empty() || c.origin != "far-field")) first = &c;
  json[key::first_crack_stress] = first ? Json(first->start_stress) : Json(nullptr);
  json[key::first_crack_type] = first ? Json(first->type) : Json(nullptr);
  json[key::first_crack_id] = first ? Json(first->id) : Json(nullptr);
  if (flaws.size() >= 2) {
    const analysis::Coalescence* co = rep.coalescences.empty() ? nullptr : &rep.coalescences.front();
    json[key::coalescence_stress] = co ? Json(co->stress) : Json(nullptr);
    json[key::coalescence_category] = co ? Json(co->category()) : Json("none");
  }
  json[key::fragments] = frags.size();
  json[key::largest_fragment_share] = frags.empty() ? 0.0 : frags.front().area / total_area;

  // report.md.
  md << "\n## Cracks\n\n" << micro.size() << " micro-cracks (broken bonds) in " << rep.cracks.size()
     << " macro-cracks of at least " << s.min_size << " (micro-cracks sharing a disc";
  if (s.link_diameters > 0) md << " or closer than " << s.link_diameters << " mean disc diameters";
  md << " link), and "
     << rep.clusters << " smaller clusters; rules in components/analysis/CRACKS.md.\n\n";
  for (size_t a = 0; a < flaws.size(); ++a)
    md << "- flaw " << flaws[a].name << ": " << (flaws[a].closed ? "closed" : "open") << ", " << flaws[a].length * 1e3
       << " mm at " << flaws[a].angle * 180 / M_PI << "°, aperture " << flaws[a].aperture * 1e3 << " mm\n";
  for (const Json& g : pairs)
    md << "- " << g["flaws"][0].get<std::string>() << "–" << g["flaws"][1].get<std::string>() << ": ligament "
       << g["ligament"].get<double>() * 1e3 << " mm, bridging angle " << g["bridging_angle_deg"].get<double>() << "°, overlap "
       << g["overlap"].get<double>() * 1e3 << " mm, spacing " << g["spacing"].get<double>() * 1e3 << " mm\n";
  if (first)
    md << "\nFirst crack" << (flaws.empty() ? "" : " at a flaw") << ": #" << first->id << " (" << first->type << ") at "
       << first->start_stress / 1e6 << " MPa.\n";
  for (const analysis::Coalescence& c : rep.coalescences)
    md << "Coalescence of " << flaws[size_t(c.flaw_a)].name << " and " << flaws[size_t(c.flaw_b)].name << " at "
       << c.stress / 1e6 << " MPa through crack #" << c.crack << " (" << c.category() << ").\n";
  if (!rep.cracks.empty()) {
    md << "\n| crack | started (MPa) | where | type | micro-cracks | length (mm) | orientation (°) | to σ1 (°) | tensile share |\n"
          "|---|---|---|---|---|---|---|---|---|\n";
    for (const analysis::Crack& c : rep.cracks)
      md << "| " << c.id << " | " << c.start_stress / 1e6 << " | " << c.origin
         << (c.origin_flaw >= 0 ? " of " + flaws[size_t(c.origin_flaw)].name : "") << " | " << c.type << " | "
         << c.members.size() << " | " << c.length * 1e3 << " | " << c.orientation << " | " << c.angle_to_loading << " | "
         << c.tensile_share << " |\n";
  }
  md << "\n" << frags.size() << " fragments (discs joined by intact bonds or by their clump); the largest holds "
     << 100 * (frags.empty() ? 0.0 : frags.front().area / total_area) << " % of the area (fragments.csv).\n";

  // The maps: at the marked stresses (the first time the curve reached each before its peak), and at the end.
  if (p.size() == 0) return;
  const std::vector<double>& time = *in.time;
  const std::vector<double>& stress = *in.stress;
  const size_t peak = size_t(std::max_element(stress.begin(), stress.end()) - stress.begin());
  struct Mark {
    const char* file;
    const char* name;
    double stress;
  };
  std::vector<Mark> marks;
  auto number = [&](const char* k) { return json.contains(k) && json[k].is_number() ? json[k].get<double>() : -1.0; };
  if (first) marks.push_back({"first_crack", "first crack", first->start_stress});
  if (!rep.coalescences.empty()) marks.push_back({"coalescence", "coalescence", rep.coalescences.front().stress});
  if (number(key::sigma_ci) > 0) marks.push_back({"sigma_ci", "σ_ci", number(key::sigma_ci)});
  if (number(key::sigma_cd) > 0) marks.push_back({"sigma_cd", "σ_cd", number(key::sigma_cd)});
  // Each map draws the discs from the stored frame nearest its moment, and says how far that frame is from it in
  // axial strain, as a share of the peak strain.
  const std::vector<double>* strain = in.strain;
  double farthest = 0;
  auto percent = [](double share) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(share < 0.1 ? 2 : 0) << 100 * share;
    return o.str();
  };
  auto map_at = [&](const std::string& file, const std::string& name, double at_stress, size_t k) {
    const PositionFrames::Frame* f = in.frames ? in.frames->nearest(k, p.size()) : nullptr;
    std::ostringstream title;
    title.precision(4);
    title << "at " << name << ", " << at_stress / 1e6 << " MPa";
    if (!f) {
      title << "; discs at their final positions";
    } else if (f->point == k) {
      title << "; discs as at that moment";
    } else if (strain && f->point < strain->size() && k < strain->size() && std::abs((*strain)[peak]) > 0) {
      const double gap = std::abs((*strain)[f->point] - (*strain)[k]) / std::abs((*strain)[peak]);
      farthest = std::max(farthest, gap);
      title << "; discs as at " << percent(gap) << " % of the peak strain from it";
    } else {
      title << "; discs as " << (f->point > k ? f->point - k : k - f->point) << " record points from it";
    }
    write_whole(in.dir + "/cracks_at_" + file + ".svg", crack_map(sim, micro, micro_time, rep, time[k], title.str(), f ? &f->xy : nullptr));
  };
  md << "\nCrack maps, in sequence:";
  for (const Mark& m : marks) {
    size_t k = 0;
    while (k < peak && stress[k] < m.stress) ++k;
    map_at(m.file, m.name, m.stress, k);
    md << " [" << m.name << "](cracks_at_" << m.file << ".svg),";
  }
  map_at("peak", "the peak", stress[peak], peak);
  write_whole(in.dir + "/cracks.svg", crack_map(sim, micro, micro_time, rep, 1e300, "at the end of the test"));
  md << " [peak](cracks_at_peak.svg), and at the end:\n\n![the macro-cracks, numbered and classified](cracks.svg)\n";
  if (in.frames && in.frames->size() > 0)
    md << "\nEach map draws the discs where they were at the stored frame nearest its moment (" << in.frames->size()
       << " frames through the phase); the farthest is " << percent(farthest) << " % of the peak strain from its moment.\n";
  else
    md << "\nThe maps draw the discs at their final positions (no frames were stored).\n";
}

}  // namespace rockdem
