// `series`: one row of boundary and contact measurements every N steps, to series.csv.
#include <iomanip>

#include "framework/csv.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Series final : public Recorder {
 public:
  Series(uint64_t every, std::string file) : every_(every), file_(std::move(file)) {}
  uint64_t interval() const override { return every_; }

  void begin(const RunContext& ctx) override {
    if (ctx.run_dir.empty()) return;
    csv_.open(ctx.run_dir + "/" + file_,
              {"phase", "step", "time[s]", "axial_strain[-]", "lateral_strain[-]", "volumetric_strain[-]",
               "width[m]", "height[m]", "stress_left[Pa]", "stress_right[Pa]", "stress_bottom[Pa]",
               "stress_top[Pa]", "axial_stress[Pa]", "lateral_stress[Pa]", "deviatoric_stress[Pa]",
               "sxx_contacts[Pa]", "syy_contacts[Pa]", "sxy_contacts[Pa]", "contacts[-]", "wall_contacts[-]",
               "coordination[-]", "kinetic_energy[J]", "strain_energy[J]", "unbalanced_ratio[-]"});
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
      << m.kinetic_energy << ',' << m.strain_energy << ',' << m.unbalanced_ratio << '\n';
  }

  void finish() override { csv_.finish(); }

 private:
  uint64_t every_;
  std::string file_;
  CsvWriter csv_;
};

}  // namespace

void register_recorders(Catalog& c) {
  ParamTable t;
  t.integer("every", "steps between rows").def(int64_t(200)).min(1);
  t.string("file", "file name in the run folder").def("series.csv");
  c.recorders.add({"series", "strains, wall stresses, contact stress tensor, coordination, energies", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     return std::make_unique<Series>(uint64_t(p.integer("every")), p.str("file"));
                   }});
}

}  // namespace rockdem
