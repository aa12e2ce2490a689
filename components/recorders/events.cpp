// `events`: every bond break of the run — step, time, the two particles, contact point, normal, failure mode
// and the loads that broke it — to events.csv (the same table is in run.h5 under /events).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "components/recorders/outline.hpp"
#include "framework/csv.hpp"
#include "framework/file_io.hpp"
#include "framework/recorder.hpp"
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
    if (!sim.events.empty()) write_crack_map(sim);
  }

  // The crack map: the specimen's discs, and each broken bond as a short crack across its contact point
  // (perpendicular to the contact normal), coloured by failure mode.
  void write_crack_map(const Simulation& sim) const {
    const Particles& p = sim.scene.particles;
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (size_t i = 0; i < p.size(); ++i) {
      if (p.fixed[i] == (fix_x | fix_y | fix_rotation)) continue;  // frozen outside the box: not the specimen
      lo = lo.cwiseMin(Vec2(p.pos[i].array() - p.radius[i]));
      hi = hi.cwiseMax(Vec2(p.pos[i].array() + p.radius[i]));
    }
    const double width = 640, scale = width / std::max(hi.x() - lo.x(), 1e-300);
    const double height = (hi.y() - lo.y()) * scale;
    auto X = [&](double x) { return (x - lo.x()) * scale; };
    auto Y = [&](double y) { return height - (y - lo.y()) * scale; };
    std::ostringstream o;
    o.precision(5);
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height + 40
      << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n<g fill='none' stroke='#bbb' stroke-width='0.5'>\n";
    for (size_t i = 0; i < p.size(); ++i)
      o << "<circle cx='" << X(p.pos[i].x()) << "' cy='" << Y(p.pos[i].y()) << "' r='" << p.radius[i] * scale << "'/>\n";
    o << "</g>\n<polygon fill='none' stroke='#444' stroke-width='1' points='";
    for (const Vec2& q : specimen_outline(p)) o << X(q.x()) << "," << Y(q.y()) << " ";
    o << "'/>\n<g stroke-width='2'>\n";
    for (const BondEvent& e : sim.events) {
      const double half = 0.5 * std::min(p.radius[e.i], p.radius[e.j]);
      const Vec2 t = perp(e.normal) * half, a = e.point - t, b = e.point + t;
      o << "<line x1='" << X(a.x()) << "' y1='" << Y(a.y()) << "' x2='" << X(b.x()) << "' y2='" << Y(b.y())
        << "' stroke='" << break_modes[size_t(e.mode)].colour << "'/>\n";
    }
    o << "</g>\n";
    const BreakCounts count = count_breaks(sim.events);
    double x = 10;
    for (size_t k = 1; k < break_modes.size(); ++k) {
      o << "<text x='" << x << "' y='" << height + 25 << "' font-size='12' fill='" << break_modes[k].colour << "'>"
        << break_modes[k].name << " " << count[k] << "</text>\n";
      x += 120;
    }
    const double bar_length = scale_bar_length(hi.x() - lo.x()), bar = bar_length * scale;
    // A bar, not a line: every <line> of this map is a break.
    o << "<rect x='" << width - 20 - bar << "' y='" << height + 29 << "' width='" << bar << "' height='3' fill='#000'/>\n<text x='" << width - 20 << "' y='" << height + 20
      << "' text-anchor='end' font-size='11'>" << scale_bar_label(bar_length) << "</text>\n</svg>\n";
    write_whole(dir_ + "/crack_map.svg", o.str());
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
