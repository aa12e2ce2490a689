// `series`: one row of boundary and contact measurements every N steps, to series.csv (the interior strain last).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "framework/csv.hpp"
#include "framework/file_io.hpp"
#include "framework/recorder.hpp"
#include "framework/registry.hpp"
#include "framework/svg_plot.hpp"

namespace rockdem {

namespace {

class Series final : public Recorder {
 public:
  Series(uint64_t every, std::string file, bool plot) : every_(every), file_(std::move(file)), plot_(plot) {}
  uint64_t interval() const override { return every_; }

  void begin(const RunContext& ctx) override {
    if (ctx.run_dir.empty()) return;
    run_dir_ = ctx.run_dir;
    user_columns_ = ctx.user_columns;
    std::vector<std::string> header = {"phase", "step", "time[s]", "axial_strain[-]", "lateral_strain[-]", "volumetric_strain[-]",
               "width[m]", "height[m]", "stress_left[Pa]", "stress_right[Pa]", "stress_bottom[Pa]",
               "stress_top[Pa]", "axial_stress[Pa]", "lateral_stress[Pa]", "deviatoric_stress[Pa]",
               "sxx_contacts[Pa]", "syy_contacts[Pa]", "sxy_contacts[Pa]", "contacts[-]", "wall_contacts[-]",
               "coordination[-]", "kinetic_energy[J]", "strain_energy[J]", "unbalanced_ratio[-]", "bonds_intact[-]",
               "bonds_broken[-]", "released_energy[J]"};
    header.insert(header.end(), user_columns_.begin(), user_columns_.end());
    // After every earlier column (the user's too), so that no column moves.
    header.insert(header.end(), {"interior_axial_strain[-]", "interior_lateral_strain[-]"});
    if (auto it = ctx.resume_bytes.find(file_); it != ctx.resume_bytes.end()) {
      csv_.reopen(ctx.run_dir + "/" + file_, it->second);
      reload_curves(ctx.run_dir + "/" + file_ + ".part", it->second);
    } else
      csv_.open(ctx.run_dir + "/" + file_, header);
    csv_.row() << std::setprecision(10);
  }

  void record(const Simulation& sim, const std::string& phase, const Measures& m) override {
    if (!csv_.is_open()) return;
    auto& o = csv_.row();
    o << phase << ',' << sim.scene.step << ',' << sim.scene.time << ',' << m.axial_strain << ','
      << m.lateral_strain << ',' << m.volumetric_strain << ',' << m.width << ',' << m.height << ','
      << m.stress_left << ',' << m.stress_right << ',' << m.stress_bottom << ',' << m.stress_top << ','
      << m.axial_stress << ',' << m.lateral_stress << ',' << m.deviator << ',' << m.sxx << ',' << m.syy << ','
      << m.sxy << ',' << m.contacts << ',' << m.wall_contacts << ',' << m.coordination << ','
      << m.kinetic_energy << ',' << m.strain_energy << ',' << m.unbalanced_ratio << ',' << m.bonds_intact << ','
      << m.bonds_broken << ',' << m.released_energy;
    for (const auto& c : user_columns_) {
      o << ',';
      if (auto it = sim.user_values.find(c); it != sim.user_values.end()) o << it->second;
    }
    // The interior strain (affine fit to the discs away from the boundaries); empty where not measured.
    for (double v : {m.interior_axial_strain, m.interior_lateral_strain}) {
      o << ',';
      if (std::isfinite(v)) o << v;
    }
    o << '\n';
    if (plot_ && m.box) {
      if (curves_.empty() || curves_.back().phase != phase) curves_.push_back({phase, {}, {}, {}, {}});
      Curve& c = curves_.back();
      c.axial.push_back(100 * m.axial_strain);
      c.deviator.push_back(m.deviator / 1e6);
      c.volumetric.push_back(100 * m.volumetric_strain);
      c.lateral.push_back(m.lateral_stress / 1e6);
    }
  }

  std::string stream_name() const override { return file_; }
  uint64_t stream_bytes() override { return csv_.is_open() ? csv_.bytes() : 0; }

  void finish(const Simulation&) override {
    csv_.finish();
    if (plot_ && !run_dir_.empty() && !curves_.empty()) write_plot();
  }

 private:
  // Resuming: the picture must show the rows written before the checkpoint too.
  void reload_curves(const std::string& path, uint64_t bytes) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (uint64_t(in.tellg()) < bytes && std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      if (cells.size() < 15) continue;
      if (curves_.empty() || curves_.back().phase != cells[0]) curves_.push_back({cells[0], {}, {}, {}, {}});
      Curve& c = curves_.back();
      c.axial.push_back(100 * std::stod(cells[3]));
      c.volumetric.push_back(100 * std::stod(cells[5]));
      c.lateral.push_back(std::stod(cells[13]) / 1e6);
      c.deviator.push_back(std::stod(cells[14]) / 1e6);
    }
  }

  // The stress–strain picture beside the table: deviator, volumetric strain and lateral stress against
  // axial strain, one line per phase (each phase measures strain from its own start).
  void write_plot() const {
    svg::Chart q{"deviatoric stress", "axial strain [%]", "q = axial - lateral stress [MPa]", {}};
    svg::Chart v{"volumetric strain (compression positive)", "axial strain [%]", "volumetric strain [%]", {}};
    svg::Chart l{"lateral stress", "axial strain [%]", "lateral stress [MPa]", {}};
    for (const Curve& c : curves_) {
      q.lines.push_back({c.phase, c.axial, c.deviator});
      v.lines.push_back({c.phase, c.axial, c.volumetric});
      l.lines.push_back({c.phase, c.axial, c.lateral});
    }
    std::string path = run_dir_ + "/" + std::filesystem::path(file_).stem().string() + ".svg";
    write_whole(path, svg::document({q, v, l}));
  }

  struct Curve {
    std::string phase;
    std::vector<double> axial, deviator, volumetric, lateral;
  };
  uint64_t every_;
  std::string file_;
  bool plot_;
  std::string run_dir_;
  std::vector<std::string> user_columns_;
  CsvWriter csv_;
  std::vector<Curve> curves_;
};

}  // namespace

void register_series(Catalog& c) {
  ParamTable t;
  t.integer("every", "steps between rows").def(int64_t(200)).min(1);
  t.string("file", "file name in the run folder").def("series.csv");
  t.boolean("plot", "also draw the stress–strain curves (same name, .svg)").def(true);
  c.recorders.add({"series", "strains, wall stresses, contact stress tensor, coordination, energies", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     return std::make_unique<Series>(uint64_t(p.integer("every")), p.str("file"), p.flag("plot"));
                   }});
}

}  // namespace rockdem
