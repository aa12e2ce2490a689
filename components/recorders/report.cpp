// `report`: the macro properties of a lab test, from the phase that loads the specimen, to report.json (SI
// values), report.md, report.svg and curve.csv. Compression: E and ν (the rule is stated), the peak (UCS when
// unconfined), the marked stresses σ_cc, σ_ci (from the crack volumetric strain, and independently from the
// onset of bond breakage), σ_cd, the five stages, the top/bottom platen stress ratio at the peak. Direct
// tension: the tensile strength, E and ν in tension. Brazilian: σ_t = 2P/(πDt). Bond breaks by mode for all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "components/analysis/macro_properties.hpp"
#include "components/analysis/moduli.hpp"
#include "components/analysis/report_keys.hpp"
#include "components/recorders/admissibility_section.hpp"
#include "components/recorders/crack_section.hpp"
#include "components/recorders/platen_contact.hpp"
#include "components/recorders/report_curve.hpp"
#include "components/recorders/report_picture.hpp"
#include "framework/csv.hpp"
#include "framework/file_io.hpp"
#include "framework/json.hpp"
#include "framework/recorder.hpp"
#include "framework/registry.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace {

// Every figure of report.md to four significant digits, as the table's own numbers are printed.
std::string four_digits(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

namespace key = report_keys;

enum class Test { compression, tension, brazilian };

class Report final : public Recorder {
 public:
  Report(std::string phase, Test test, uint64_t every, double lo, double hi, CrackSettings cracks)
      : phase_(std::move(phase)), test_(test), every_(every), lo_(lo), hi_(hi), cracks_(cracks) {}
  uint64_t interval() const override { return every_; }
  // The analysed points stream to curve.csv (whole once the run ends), so that a resumed run reads back the
  // points recorded before its checkpoint and analyses the whole curve.
  void begin(const RunContext& ctx) override {
    dir_ = ctx.run_dir;
    if (dir_.empty()) return;
    const std::string path = dir_ + "/curve.csv";
    if (auto it = ctx.resume_bytes.find("curve.csv"); it != ctx.resume_bytes.end()) {
      read_back(path + ".part", it->second);
      csv_.reopen(path, it->second);
    } else {
      started_ = false;
    }
  }
  std::string stream_name() const override { return "curve.csv"; }
  uint64_t stream_bytes() override { return csv_.is_open() ? csv_.bytes() : 0; }

  std::string phase_named() const override { return phase_; }
  bool needs_interior_stress(const std::string& phase) const override { return phase == phase_; }
  void record(const Simulation& sim, const std::string& phase, const Measures& m) override {
    if (phase != phase_) return;
    const Scene& s = sim.scene;
    if (!started_) {
      started_ = true;
      law_ = sim.contacts->law_name();
      hash_ = sim.specimen_hash;
      confining_ = m.lateral_stress;
      first_event_ = sim.events.size();
      bonds_at_start_ = m.bonds_intact;
      interior_count_ = m.interior_count;
      particles_ = s.particles.size();
      thickness_ = s.thickness;
      // The disc's diameter across the loading direction (its full extent, not the sliced mean width).
      double lo = 1e300, hi = -1e300, bottom = 1e300, top = -1e300;
      for (size_t i = 0; i < s.particles.size(); ++i) {
        const Vec2& x = s.particles.pos[i];
        const double r = s.particles.radius[i];
        lo = std::min(lo, x.x() - r), hi = std::max(hi, x.x() + r);
        bottom = std::min(bottom, x.y() - r), top = std::max(top, x.y() + r);
      }
      diameter_ = hi - lo;
      // For the inertial number: the mean disc diameter and the density the engine gives the discs' mass.
      double sum_d = 0, sum_m = 0, sum_v = 0;
      for (size_t i = 0; i < s.particles.size(); ++i) {
        sum_d += 2 * s.particles.radius[i];
        sum_m += s.particles.mass[i];
        sum_v += M_PI * s.particles.radius[i] * s.particles.radius[i] * s.thickness;
      }
      mean_diameter_ = s.particles.size() ? sum_d / double(s.particles.size()) : 0;
      grain_density_ = sum_v > 0 ? sum_m / sum_v : 0;
      centre_x_ = 0.5 * (lo + hi);
      centre_y_ = 0.5 * (bottom + top);
      if (!dir_.empty()) {
        std::ostringstream meta;
        meta.precision(17);
        meta << "# law=" << law_ << " specimen_hash=" << hash_ << " confining=" << confining_ << " first_event=" << first_event_
             << " particles=" << particles_ << " diameter=" << diameter_ << " thickness=" << thickness_
             << " centre_x=" << centre_x_ << " centre_y=" << centre_y_ << " mean_diameter=" << mean_diameter_
             << " grain_density=" << grain_density_ << " bonds_at_start=" << bonds_at_start_
             << " interior_discs=" << interior_count_;
        std::vector<std::string> header(curve_columns.begin(), curve_columns.end());
        header[0] = meta.str() + "\n" + header[0];
        csv_.open(dir_ + "/curve.csv", header);
      }
    }
    // Tension is analysed as a compression curve of the opposite sign: E, ν and the peak come out alike.
    const double sign = test_ == Test::tension ? -1 : 1;
    curve_.axial_strain.push_back(sign * m.axial_strain);
    curve_.lateral_strain.push_back(sign * m.lateral_strain);
    curve_.interior_axial_strain.push_back(sign * m.interior_axial_strain);
    curve_.interior_lateral_strain.push_back(sign * m.interior_lateral_strain);
    curve_.interior_axial_stress.push_back(sign * m.interior_axial_stress);
    curve_.interior_lateral_stress.push_back(sign * m.interior_lateral_stress);
    double load = 0;  // Brazilian: the mean platen force P, and the curve is σ_t = 2P/(πDt) as it grows
    if (test_ == Test::brazilian && s.box.has_platens())
      load = 0.5 * (std::abs(s.walls[s.box.top].force.dot(s.walls[s.box.top].inward)) +
                    std::abs(s.walls[s.box.bottom].force.dot(s.walls[s.box.bottom].inward)));
    platen_force_.push_back(load);
    const PlatenContact pc = test_ == Test::brazilian ? platen_contact(s, Vec2(centre_x_, centre_y_)) : PlatenContact{};
    platen_contacts_.push_back(pc.contacts), platen_arc_.push_back(pc.arc), platen_offset_.push_back(pc.offset);
    curve_.axial_stress.push_back(test_ == Test::tension     ? m.load
                                  : test_ == Test::brazilian ? analysis::brazilian_strength(load, diameter_, thickness_)
                                                             : m.axial_stress);
    curve_.cracks.push_back(double(sim.events.size() - first_event_));
    platen_ratio_.push_back(m.stress_bottom != 0 ? m.stress_top / m.stress_bottom : 0);
    time_.push_back(s.time);
    energy_ratio_.push_back(m.strain_energy > 0 ? m.kinetic_energy / m.strain_energy : 0);
    frames_.add(curve_.axial_stress.size() - 1, s.particles);
    if (csv_.is_open()) {
      csv_.row().precision(17);
      write_curve_row(csv_.row(), columns());
    }
  }

  void finish(const Simulation& sim) override {
    csv_.finish();
    if (dir_.empty() || curve_.axial_stress.size() < 10) return;
    Json json;
    std::ostringstream md;
    md.precision(4);
    const char* test_name = test_ == Test::compression ? "compression" : test_ == Test::tension ? "direct_tension" : "brazilian";
    json[key::test] = test_name;
    json[key::law] = law_;
    json[key::specimen_hash] = hash_;
    json[key::particles] = particles_;
    json[key::phase] = phase_;
    md << "# Report: " << test_name << " (phase " << phase_ << ")\n\nlaw `" << law_ << "`, " << particles_
       << " particles, specimen hash `" << hash_ << "`\n\n";
    admissibility_section(json, md, sim.contacts->inadmissible());
    md << "| property | value |\n|---|---|\n";
    try {
      if (test_ == Test::brazilian) brazilian(json, md, sim);
      else if (test_ == Test::tension) tension(json, md);
      else compression(json, md);
    } catch (const std::exception& ex) {
      json[key::error] = ex.what();
      md << "\nThe curve could not be analysed: " << ex.what() << "\n";
    }
    quasi_static(json, md);
    crack_section(json, md, sim, {first_event_, &time_, &curve_.axial_stress, &curve_.axial_strain, &frames_, mean_diameter_, dir_}, cracks_);
    write_json(dir_ + "/report.json", json);
    write_whole(dir_ + "/report.md", md.str());
  }

 private:
  void compression(Json& json, std::ostringstream& md) const {
    const analysis::Elastic e = analysis::elastic_properties(curve_, lo_, hi_);
    const analysis::Marked mk = analysis::marked_stresses(curve_, e);
    const bool unconfined = std::abs(confining_) < 1e-3 * mk.peak;
    const size_t ip = peak_index();
    json[key::confining_stress] = confining_;
    json[key::young_modulus] = e.young_modulus;
    json[key::poisson_ratio] = e.poisson_ratio;
    json[key::elastic_rule] = e.rule;
    json[key::peak_stress] = mk.peak;
    if (unconfined) json[key::ucs] = mk.peak;
    json[key::peak_strain] = mk.peak_strain;
    json[key::platen_stress_ratio_at_peak] = platen_ratio_[ip];
    json[key::sigma_cc] = mk.sigma_cc;
    json[key::sigma_ci] = mk.sigma_ci_strain >= 0 ? mk.sigma_ci_strain : mk.sigma_ci_cracks;
    json[key::sigma_ci_source] = mk.sigma_ci_strain >= 0 ? "crack volumetric strain" : "onset of bond breakage (the strain shows none)";
    json[key::sigma_ci_strain] = or_null(mk.sigma_ci_strain);
    json[key::sigma_ci_bond_breakage] = or_null(mk.sigma_ci_cracks);
    json[key::sigma_cd] = mk.sigma_cd;
    Json& stages = json[key::stages] = Json::array();
    for (const auto& st : mk.stages)
      stages.push_back({{"name", st.name}, {"stress_from", st.stress_from}, {"stress_to", st.stress_to},
                        {"strain_from", st.strain_from}, {"strain_to", st.strain_to}});
    md << "| E | " << e.young_modulus / 1e9 << " GPa |\n| ν | " << e.poisson_ratio << " |\n| "
       << (unconfined ? "UCS" : "peak stress σ1") << " | " << mk.peak / 1e6 << " MPa |\n| σ_cc | " << mk.sigma_cc / 1e6
       << " MPa |\n| σ_ci (crack volumetric strain) | "
       << (mk.sigma_ci_strain >= 0 ? four_digits(mk.sigma_ci_strain / 1e6) + " MPa" : "not seen (no departure before the peak)")
       << " |\n| σ_ci (onset of bond breakage) | "
       << (mk.sigma_ci_cracks >= 0 ? four_digits(mk.sigma_ci_cracks / 1e6) + " MPa" : "-")
       << " |\n| σ_cd (volumetric strain reversal) | " << mk.sigma_cd / 1e6 << " MPa |\n| confining stress σ3 | "
       << confining_ / 1e6 << " MPa |\n| top / bottom platen stress at the peak (quasi-static check) | " << platen_ratio_[ip]
       << " |\n\nE and ν: " << e.rule << ".\n\n| stage | stress from–to (MPa) | axial strain from–to |\n|---|---|---|\n";
    for (const auto& s : mk.stages)
      md << "| " << s.name << " | " << s.stress_from / 1e6 << " – " << s.stress_to / 1e6 << " | " << s.strain_from << " – "
         << s.strain_to << " |\n";
    // A zero-width closure stage is the physics of a bonded specimen, not a failed measurement: say so.
    if (!mk.stages.empty() && mk.stages[0].strain_to == mk.stages[0].strain_from) {
      md << "\nCrack closure has zero width: the curve is as stiff as E from its first point";
      if (!unconfined)
        md << ", which is at σ1 = σ3 = " << confining_ / 1e6 << " MPa (the confining stress the specimen was brought to "
           << "before the axial loading, so σ_cc reads as σ3)";
      md << ". A bonded specimen has no open micro-cracks or pores for the load to close, which is what the lab's "
            "closure stage is.\n";
    }
    measurements(json, md, mk);
    md << "\n![stress–strain curves and bond breaks](report.svg)\n";
    write_picture(&mk, "axial stress [MPa]");
  }

  // What a reviewer checks beside E and ν: E and ν of the interior (its strain and stress), the ISRM moduli, the strains and the
  // damage at the points they are read at, and the flags of a curve not to be taken at face value.
  void measurements(Json& json, std::ostringstream& md, const analysis::Marked& mk) const {
    const analysis::Moduli mod = analysis::isrm_moduli(curve_);
    std::vector<std::string> flags = analysis::curve_flags(curve_, mk, mod);
    const size_t ip = peak_index();
    if (!analysis::quasi_static_at_peak(platen_ratio_[ip], energy_ratio_[ip])) flags.push_back("not_quasi_static");
    auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(); };
    auto shown = [](double v, double scale, const char* unit) {
      return std::isfinite(v) ? four_digits(v / scale) + unit : std::string("–");
    };
    double e_in = std::nan(""), nu_in = std::nan("");
    std::string interior_note = "not measured (fewer than " + std::to_string(interior_min_discs) + " interior discs)";
    try {
      const analysis::Elastic ei = analysis::interior_elastic(curve_, lo_, hi_);
      e_in = ei.young_modulus, nu_in = ei.poisson_ratio;
      interior_note = std::to_string(interior_count_) + " discs";
    } catch (const std::invalid_argument& ex) {
      if (interior_count_ >= interior_min_discs) interior_note = ex.what();
    }
    const double broken_fraction = bonds_at_start_ > 0 ? mod.breaks_at_half / double(bonds_at_start_) : std::nan("");
    json[key::young_modulus_interior] = number(e_in);
    json[key::poisson_ratio_interior] = number(nu_in);
    json[key::interior_discs] = interior_count_;
    json[key::tangent_modulus_at_half_peak] = number(mod.tangent_half);
    json[key::secant_modulus_at_half_peak] = number(mod.secant_half);
    json[key::poisson_ratio_tangent_at_half_peak] = number(mod.poisson_tangent_half);
    json[key::initial_tangent_modulus] = number(mod.initial_tangent);
    json[key::axial_strain_at_peak] = mod.axial_strain_at_peak;
    json[key::lateral_strain_at_peak] = mod.lateral_strain_at_peak;
    json[key::bonds_at_start] = bonds_at_start_;
    json[key::broken_bond_fraction_at_half_peak] = number(broken_fraction);
    Json& fl = json[key::flags] = Json::array();
    std::string listed;
    for (const auto& f : flags) fl.push_back(f), listed += (listed.empty() ? "" : ", ") + f;
    const long dip = analysis::second_peak_dip(curve_, mod);
    json[key::second_peak_dip_stress] = dip >= 0 ? Json(curve_.axial_stress[size_t(dip)]) : Json();
    if (dip >= 0) listed += " (the tangent first dips at " + four_digits(curve_.axial_stress[size_t(dip)] / 1e6) + " MPa)";
    for (const auto& st : mk.stages)
      if (st.strain_to == st.strain_from) listed += "; zero width: " + st.name;
    auto row = [&md](const std::string& label, const std::string& value) { md << "| " << label << " | " << value << " |\n"; };
    std::ostringstream at_peak;
    at_peak << mod.axial_strain_at_peak << " / " << mod.lateral_strain_at_peak;
    md << "\n| measurement | value |\n|---|---|\n";
    row("E, interior (strain and stress)", shown(e_in, 1e9, " GPa"));
    row("ν, interior (strain and stress)", shown(nu_in, 1, ""));
    row("interior discs", interior_note);
    row("initial tangent modulus (5–20 % of the peak)", shown(mod.initial_tangent, 1e9, " GPa"));
    row("tangent modulus at 50 % of the peak", shown(mod.tangent_half, 1e9, " GPa"));
    row("secant modulus at 50 % of the peak", shown(mod.secant_half, 1e9, " GPa"));
    row("tangent ν at 50 % of the peak", shown(mod.poisson_tangent_half, 1, ""));
    row("axial / lateral strain at the peak", at_peak.str());
    row("bonds broken by 50 % of the peak / bonds at the start", shown(broken_fraction, 1, ""));
    row("flags", listed.empty() ? "none" : listed);
    md << "\nInterior strain: the least-squares affine displacement field of the discs whose centres lay, at the start of "
          "the phase, more than max(15 %, 3 mean diameters) inside the specimen's rectangle; E and ν from it over the window "
          "of E and ν. Tangent at 50 %: the contiguous pre-peak points with σ within 40–60 % of the peak around the first "
          "point at 50 %; secant: 0.5 σ_p over the axial strain there. second_peak: the tangent, smoothed over ±2.5 % of "
          "the peak strain, falls below 30 % of the initial tangent before the peak and recovers to 50 % of it.\n";
  }

  void tension(Json& json, std::ostringstream& md) const {
    const analysis::Elastic e = analysis::elastic_properties(curve_, lo_, hi_);
    const size_t ip = peak_index();
    json[key::young_modulus] = e.young_modulus;
    json[key::poisson_ratio] = e.poisson_ratio;
    json[key::elastic_rule] = e.rule + " (in tension)";
    json[key::tensile_strength] = curve_.axial_stress[ip];
    json[key::peak_stress] = -curve_.axial_stress[ip];
    json[key::peak_strain] = -curve_.axial_strain[ip];
    md << "| direct tensile strength | " << curve_.axial_stress[ip] / 1e6 << " MPa |\n| E (tension) | "
       << e.young_modulus / 1e9 << " GPa |\n| ν (tension) | " << e.poisson_ratio << " |\n| axial strain at the peak | "
       << -curve_.axial_strain[ip] << " |\n\nE and ν: " << e.rule << ".\n\n![tensile stress and bond breaks](report.svg)\n";
    write_picture(nullptr, "tensile stress [MPa]");
  }

  void brazilian(Json& json, std::ostringstream& md, const Simulation& sim) const {
    const size_t ip = size_t(std::max_element(platen_force_.begin(), platen_force_.end()) - platen_force_.begin());
    const double p = platen_force_[ip];
    if (!(p > 0)) throw std::runtime_error("the platens carried no load");
    const double st = analysis::brazilian_strength(p, diameter_, thickness_);
    // Valid as in the lab only when the disc split through its centre: breaks within D/4 of the centre. A disc
    // that failed under a platen (a point load crushing its pole) gives a load that 2P/(πDt) misreads.
    size_t central = 0;
    for (size_t k = first_event_; k < sim.events.size(); ++k)
      if (std::hypot(sim.events[k].point.x() - centre_x_, sim.events[k].point.y() - centre_y_) < 0.25 * diameter_) ++central;
    const bool split = central > 0;
    json[key::tensile_strength] = st;
    json[key::peak_load] = p;
    json[key::diameter] = diameter_;
    json[key::peak_strain] = curve_.axial_strain[ip];
    json[key::central_breaks] = central;
    json[key::split_through_centre] = split;
    json[key::platen_contacts_at_peak] = platen_contacts_[ip];
    json[key::platen_contact_arc_at_peak] = platen_arc_[ip];
    json[key::platen_contact_offset_at_peak] = platen_offset_[ip];

    md << "| Brazilian tensile strength σ_t = 2P/(πDt) | " << st / 1e6 << " MPa |\n| peak load P | " << p / 1e3
       << " kN |\n| disc diameter D | " << diameter_ * 1e3 << " mm |\n| thickness t | " << thickness_
       << " m |\n| bonds broken within D/4 of the centre | " << central << " |\n| contacts on a platen at the peak (mean over the platens it touches) | "
       << platen_contacts_[ip] << " |\n| the arc of the disc they load, at the peak | " << platen_arc_[ip] * 180 / M_PI
       << "° |\n| their mean direction off the loading axis, at the peak | " << platen_offset_[ip] * 180 / M_PI << "° |\n\n"
       << (split ? "" : "**Not a valid Brazilian test: no bond broke near the centre; the disc failed under a platen.**\n\n")
       << "![Brazilian stress 2P/(πDt) and bond breaks](report.svg)\n";
    write_picture(nullptr, "2P/(πDt) [MPa]");
  }

  // How far from quasi-static the test ran, at the peak of its curve: kinetic over strain energy, and the
  // inertial number I = ε̇·d̄·√(ρ/p) (GDR MiDi 2004; I below about 1e-3 is quasi-static), ε̇ the axial strain
  // rate over the record interval before the peak, d̄ the mean disc diameter, ρ the discs' density, p the
  // mean of the axial and lateral stress magnitudes (the tensile stress in tension).
  void quasi_static(Json& json, std::ostringstream& md) const {
    const size_t ip = test_ == Test::brazilian
                          ? size_t(std::max_element(platen_force_.begin(), platen_force_.end()) - platen_force_.begin())
                          : peak_index();
    const size_t before = ip > 0 ? ip - 1 : 0;
    const double dt = time_[ip] - time_[before];
    const double rate = dt > 0 ? std::abs(curve_.axial_strain[ip] - curve_.axial_strain[before]) / dt : 0;
    const double p = test_ == Test::compression ? 0.5 * (std::abs(curve_.axial_stress[ip]) + std::abs(confining_))
                                                : std::abs(curve_.axial_stress[ip]);
    const double inertial = p > 0 ? rate * mean_diameter_ * std::sqrt(grain_density_ / p) : std::nan("");
    json[key::kinetic_to_strain_energy_at_peak] = energy_ratio_[ip];
    json[key::inertial_number_at_peak] = inertial;
    md << "\n| quasi-static check at the peak | value |\n|---|---|\n| kinetic / strain energy | " << energy_ratio_[ip]
       << " |\n| inertial number I = ε̇·d̄·√(ρ/p) | " << inertial << " |\n";
  }

  // A marked stress the curve does not show.
  static Json or_null(double v) { return v < 0 ? Json() : Json(v); }

  size_t peak_index() const {
    return size_t(std::max_element(curve_.axial_stress.begin(), curve_.axial_stress.end()) - curve_.axial_stress.begin());
  }

  // Resuming: the points and the first record's facts, from the part of curve.csv the checkpoint covers.
  void read_back(const std::string& path, uint64_t bytes) {
    std::ifstream in(path);
    std::string text(bytes, '\0');
    in.read(text.data(), std::streamsize(bytes));
    text.resize(size_t(in.gcount()));
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);  // # law=... specimen_hash=...
    std::istringstream meta(line.substr(line.find(' ') + 1));
    for (std::string kv; meta >> kv;) {
      const std::string k = kv.substr(0, kv.find('=')), v = kv.substr(kv.find('=') + 1);
      if (k == "law") law_ = v;
      else if (k == "specimen_hash") hash_ = v;
      else if (k == "confining") confining_ = std::stod(v);
      else if (k == "first_event") first_event_ = std::stoul(v);
      else if (k == "particles") particles_ = std::stoul(v);
      else if (k == "diameter") diameter_ = std::stod(v);
      else if (k == "thickness") thickness_ = std::stod(v);
      else if (k == "centre_x") centre_x_ = std::stod(v);
      else if (k == "centre_y") centre_y_ = std::stod(v);
      else if (k == "mean_diameter") mean_diameter_ = std::stod(v);
      else if (k == "grain_density") grain_density_ = std::stod(v);
      else if (k == "bonds_at_start") bonds_at_start_ = std::stoul(v);
      else if (k == "interior_discs") interior_count_ = std::stoul(v);
    }
    std::getline(lines, line);  // column names
    read_curve_rows(lines, columns(), path);
    started_ = !curve_.axial_stress.empty();
  }

  void write_picture(const analysis::Marked* mk, const std::string& stress_label) const {
    write_whole(dir_ + "/report.svg", report_picture(curve_, mk, stress_label, test_ == Test::compression, test_ == Test::tension,
                                                      test_ == Test::brazilian));
  }

  // The points in curve_columns' order.
  CurveColumns columns() {
    return {&curve_.axial_strain, &curve_.lateral_strain, &curve_.axial_stress, &curve_.cracks, &platen_ratio_, &platen_force_,
            &time_, &energy_ratio_, &curve_.interior_axial_strain, &curve_.interior_lateral_strain, &platen_contacts_,
            &platen_arc_, &platen_offset_, &curve_.interior_axial_stress, &curve_.interior_lateral_stress};
  }

  std::string phase_;
  Test test_;
  std::string dir_, law_, hash_;
  uint64_t every_;
  double lo_, hi_;
  CrackSettings cracks_;
  double confining_ = 0, diameter_ = 0, thickness_ = 1, centre_x_ = 0, centre_y_ = 0;
  size_t first_event_ = 0, particles_ = 0, bonds_at_start_ = 0, interior_count_ = 0;
  analysis::Curve curve_;
  std::vector<double> platen_ratio_, platen_force_, time_, energy_ratio_, platen_contacts_, platen_arc_, platen_offset_;
  double mean_diameter_ = 0, grain_density_ = 0;
  bool started_ = false;
  CsvWriter csv_;
  PositionFrames frames_;  // for the crack maps at their moments (after a resume, from the resume on)
};

}  // namespace

void register_report(Catalog& c) {
  ParamTable t;
  t.string("phase", "the phase that loads the specimen (its curves are analysed)");
  t.choice("test", {"compression", "direct_tension", "brazilian"}, "what the phase is: uniaxial/biaxial compression, direct tension (grips), Brazilian disc").def("compression");
  t.integer("every", "steps between the points of the analysed curves").def(int64_t(50)).min(1);
  t.number("elastic_from", units::none, "E and ν are fitted from this fraction of the peak stress").def(0.3).min(0).below(1);
  t.number("elastic_to", units::none, "… to this fraction").def(0.5).above(0).max(1);
  add_crack_params(t);
  c.recorders.add({"report", "macro properties of a lab test: E, ν, peak/UCS, σ_cc, σ_ci, σ_cd, stages; tensile strength (direct, Brazilian); breaks", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     if (p.num("elastic_from") >= p.num("elastic_to")) p.node("elastic_to").fail("must be above elastic_from");
                     const Test test = p.str("test") == "brazilian" ? Test::brazilian : p.str("test") == "direct_tension" ? Test::tension : Test::compression;
                     return std::make_unique<Report>(p.str("phase"), test, uint64_t(p.integer("every")), p.num("elastic_from"),
                                                     p.num("elastic_to"), read_crack_settings(p));
                   }});
}

}  // namespace rockdem
