// `report`: the macro properties of a compression test, from the phase that loads the specimen — E and ν
// (the rule is stated), the peak (UCS when unconfined), the marked stresses σ_cc, σ_ci (from the crack
// volumetric strain, and independently from the onset of bond breakage), σ_cd, the five stages, bond breaks by
// mode — to report.json (SI values) and report.md.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "components/analysis/macro_properties.hpp"
#include "framework/registry.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace {

class Report final : public Recorder {
 public:
  Report(std::string phase, uint64_t every, double lo, double hi) : phase_(std::move(phase)), every_(every), lo_(lo), hi_(hi) {}
  uint64_t interval() const override { return every_; }
  void begin(const RunContext& ctx) override { dir_ = ctx.run_dir; }

  void record(const Simulation& sim, const std::string& phase, const Measures& m) override {
    if (phase != phase_) return;
    if (curve_.axial_stress.empty()) {
      law_ = sim.contacts->law_name();
      hash_ = specimen_hash(sim.scene.particles);
      confining_ = m.lateral_stress;
      first_event_ = sim.events.size();
    }
    curve_.axial_strain.push_back(m.axial_strain);
    curve_.lateral_strain.push_back(m.lateral_strain);
    curve_.axial_stress.push_back(m.axial_stress);
    curve_.cracks.push_back(double(sim.events.size() - first_event_));
  }

  void finish(const Simulation& sim) override {
    if (dir_.empty() || curve_.axial_stress.size() < 10) return;
    size_t by_mode[6] = {};
    for (size_t k = first_event_; k < sim.events.size(); ++k) ++by_mode[size_t(sim.events[k].mode)];
    std::ostringstream json, md;
    json.precision(10);
    md.precision(4);
    json << "{\n  \"law\": \"" << law_ << "\",\n  \"specimen_hash\": \"" << hash_ << "\",\n  \"phase\": \"" << phase_
         << "\",\n  \"confining_stress\": " << confining_ << ",\n";
    md << "# Report: phase " << phase_ << "\n\nlaw `" << law_ << "`, specimen hash `" << hash_ << "`\n\n";
    try {
      const analysis::Elastic e = analysis::elastic_properties(curve_, lo_, hi_);
      const analysis::Marked mk = analysis::marked_stresses(curve_, e);
      const bool unconfined = std::abs(confining_) < 1e-3 * mk.peak;
      json << "  \"young_modulus\": " << e.young_modulus << ",\n  \"poisson_ratio\": " << e.poisson_ratio
           << ",\n  \"elastic_rule\": \"" << e.rule << "\",\n  \"peak_stress\": " << mk.peak << ",\n";
      if (unconfined) json << "  \"ucs\": " << mk.peak << ",\n";
      json << "  \"peak_strain\": " << mk.peak_strain << ",\n  \"sigma_cc\": " << mk.sigma_cc << ",\n  \"sigma_ci\": "
           << mk.sigma_ci_strain << ",\n  \"sigma_ci_bond_breakage\": " << mk.sigma_ci_cracks << ",\n  \"sigma_cd\": "
           << mk.sigma_cd << ",\n  \"stages\": [";
      for (size_t k = 0; k < mk.stages.size(); ++k) {
        const auto& s = mk.stages[k];
        json << (k ? ", " : "") << "{\"name\": \"" << s.name << "\", \"stress_from\": " << s.stress_from
             << ", \"stress_to\": " << s.stress_to << ", \"strain_from\": " << s.strain_from << ", \"strain_to\": " << s.strain_to << "}";
      }
      json << "],\n";
      md << "| property | value |\n|---|---|\n| E | " << e.young_modulus / 1e9 << " GPa |\n| ν | " << e.poisson_ratio
         << " |\n| " << (unconfined ? "UCS" : "peak stress") << " | " << mk.peak / 1e6 << " MPa |\n| σ_cc | "
         << mk.sigma_cc / 1e6 << " MPa |\n| σ_ci (crack volumetric strain) | " << mk.sigma_ci_strain / 1e6
         << " MPa |\n| σ_ci (onset of bond breakage) | " << (mk.sigma_ci_cracks >= 0 ? std::to_string(mk.sigma_ci_cracks / 1e6) + " MPa" : "-")
         << " |\n| σ_cd (volumetric strain reversal) | " << mk.sigma_cd / 1e6 << " MPa |\n| confining stress | "
         << confining_ / 1e6 << " MPa |\n\nE and ν: " << e.rule << ".\n\n| stage | stress from–to (MPa) | axial strain from–to |\n|---|---|---|\n";
      for (const auto& s : mk.stages)
        md << "| " << s.name << " | " << s.stress_from / 1e6 << " – " << s.stress_to / 1e6 << " | " << s.strain_from << " – " << s.strain_to << " |\n";
      md << "\n![stress–strain curves and bond breaks](report.svg)\n";
      write_picture(mk);
    } catch (const std::exception& ex) {
      json << "  \"error\": \"" << ex.what() << "\",\n";
      md << "The curve could not be analysed: " << ex.what() << "\n";
    }
    json << "  \"bonds_broken\": {";
    md << "\n| bond breaks | count |\n|---|---|\n";
    for (int k = 1; k <= 5; ++k) {
      json << (k > 1 ? ", " : "") << "\"" << break_mode_name(BreakMode(k)) << "\": " << by_mode[k];
      md << "| " << break_mode_name(BreakMode(k)) << " | " << by_mode[k] << " |\n";
    }
    json << "}\n}\n";
    write(dir_ + "/report.json", json.str());
    write(dir_ + "/report.md", md.str());
  }

 private:
  static void write(const std::string& path, const std::string& text) {
    {
      std::ofstream out(path + ".part");
      out << text;
    }
    std::filesystem::rename(path + ".part", path);
  }
  // FNV-1a over the bits of positions and radii: two runs with the same hash started from the same specimen.
  static std::string specimen_hash(const Particles& p) {
    uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, size_t n) {
      const auto* b = static_cast<const unsigned char*>(data);
      for (size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
    };
    mix(p.pos.data(), p.pos.size() * sizeof(Vec2));
    mix(p.radius.data(), p.radius.size() * sizeof(double));
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
    return buf;
  }

  // Axial stress against axial, lateral and volumetric strain; below it, the cumulative bond breaks; the stage
  // bounds marked on both.
  void write_picture(const analysis::Marked& mk) const {
    svg::Chart curves{"axial stress against strain", "strain [%] (compression positive)", "axial stress [MPa]", {}, {}};
    svg::Line ax{"axial", {}, {}}, lat{"lateral", {}, {}}, vol{"volumetric", {}, {}};
    svg::Chart breaks{"cumulative bond breaks", "axial strain [%]", "bond breaks", {}, {}};
    svg::Line br{"breaks", {}, {}};
    for (size_t k = 0; k < curve_.axial_stress.size(); ++k) {
      const double s = curve_.axial_stress[k] / 1e6;
      ax.x.push_back(100 * curve_.axial_strain[k]), ax.y.push_back(s);
      lat.x.push_back(100 * curve_.lateral_strain[k]), lat.y.push_back(s);
      vol.x.push_back(100 * (curve_.axial_strain[k] + curve_.lateral_strain[k])), vol.y.push_back(s);
      br.x.push_back(100 * curve_.axial_strain[k]), br.y.push_back(curve_.cracks[k]);
    }
    curves.lines = {ax, lat, vol};
    breaks.lines = {br};
    const char* names[4] = {"σcc", "σci", "σcd", "peak"};
    for (int k = 0; k < 4; ++k) breaks.marks.push_back({100 * mk.stages[size_t(k)].strain_to, names[k]});
    write(dir_ + "/report.svg", svg::document({curves, breaks}));
  }

  std::string phase_, dir_, law_, hash_;
  uint64_t every_;
  double lo_, hi_, confining_ = 0;
  size_t first_event_ = 0;
  analysis::Curve curve_;
};

}  // namespace

void register_report(Catalog& c) {
  ParamTable t;
  t.string("phase", "the phase that loads the specimen (its curves are analysed)");
  t.integer("every", "steps between the points of the analysed curves").def(int64_t(50)).min(1);
  t.number("elastic_from", units::none, "E and ν are fitted from this fraction of the peak stress").def(0.3).min(0).below(1);
  t.number("elastic_to", units::none, "… to this fraction").def(0.5).above(0).max(1);
  c.recorders.add({"report", "macro properties of a compression test: E, ν, peak/UCS, σ_cc, σ_ci, σ_cd, stages, breaks", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     if (p.num("elastic_from") >= p.num("elastic_to")) p.node("elastic_to").fail("must be above elastic_from");
                     return std::make_unique<Report>(p.str("phase"), uint64_t(p.integer("every")), p.num("elastic_from"),
                                                     p.num("elastic_to"));
                   }});
}

}  // namespace rockdem
