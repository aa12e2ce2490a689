// `events`: every bond break of the run — step, time, the two particles, contact point, normal, failure mode
// and the loads that broke it — to events.csv (the same table is in run.h5 under /events).
#include <iomanip>

#include "framework/csv.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Events final : public Recorder {
 public:
  explicit Events(std::string file) : file_(std::move(file)) {}
  uint64_t interval() const override { return ~uint64_t(0) >> 1; }  // writes once, at the end
  void begin(const RunContext& ctx) override { dir_ = ctx.run_dir; }
  void record(const Simulation&, const std::string&, const Measures&) override {}
  void finish(const Simulation& sim) override {
    if (dir_.empty()) return;
    CsvWriter csv;
    csv.open(dir_ + "/" + file_, {"step", "time[s]", "particle_i", "particle_j", "x[m]", "y[m]", "normal_x[-]",
                                  "normal_y[-]", "mode", "normal_force[N]", "shear_force[N]", "moment[N*m]",
                                  "released_energy[J]"});
    auto& o = csv.row();
    o << std::setprecision(10);
    for (const BondEvent& e : sim.events)
      o << e.step << ',' << e.time << ',' << e.i << ',' << e.j << ',' << e.point.x() << ',' << e.point.y() << ','
        << e.normal.x() << ',' << e.normal.y() << ',' << break_mode_name(e.mode) << ',' << e.fn << ',' << e.fs
        << ',' << e.moment << ',' << e.energy << '\n';
    csv.finish();
  }

 private:
  std::string file_, dir_;
};

}  // namespace

void register_events(Catalog& c) {
  ParamTable t;
  t.string("file", "file name in the run folder").def("events.csv");
  c.recorders.add({"events", "every bond break: where, how, under which loads", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     return std::make_unique<Events>(p.str("file"));
                   }});
}

}  // namespace rockdem
