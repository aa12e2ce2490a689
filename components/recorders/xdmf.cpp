// `xdmf`: the run as a time series for ParaView. Every N steps one HDF5 file, FOLDER/step_<step>.h5, holds
// the discs (centre, radius, velocity, rotation, stress, share of their bonds broken), the bonds (pairs of
// discs with their state and break mode) and the walls (segments; an arc as a polyline of short ones); three
// XDMF indexes, FOLDER/discs.xdmf, bonds.xdmf and walls.xdmf, make a Temporal collection of Uniform grids of them.
//
// Three indexes, not one with a Spatial collection per step: meshio's TimeSeriesReader reads one Uniform grid
// per step (it refuses nested collections), and ParaView's Glyph filter would glyph every point of the bonds'
// grid too (it holds the discs' centres) if the bonds were a block of the discs' dataset.
//
// Each frame file and each index is written whole under a temporary name and renamed into place. The indexes
// are rewritten when the series has 1, 2, 4, 8… frames, when a phase starts and at the end, so that writing them
// costs O(frames) in all rather than O(frames²): a killed run leaves indexes that open, of at least half the
// frames written until then (a resumed run rebuilds them from the frame files).
#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "framework/file_io.hpp"
#include "framework/hdf5_file.hpp"
#include "framework/recorder.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

// The state codes of a bond's cell; the break mode is the code of break_modes.hpp (0 while intact).
constexpr uint32_t bond_intact = 1, bond_broken = 2;

struct Frame {
  uint64_t step = 0;
  double time = 0;
  size_t discs = 0, bonds = 0, walls = 0;  // walls: the walls' segments (an arc is arc_segments of them)
};

constexpr int arc_segments = 32;

std::string frame_file(uint64_t step) {
  char name[40];
  std::snprintf(name, sizeof name, "step_%012" PRIu64 ".h5", step);
  return name;
}

bool is_frame_file(const std::string& name) { return name.starts_with("step_") && name.ends_with(".h5"); }

// One DataItem: an HDF5 dataset of the frame's file, or (no values) an empty inline array, since an HDF5
// dataset of size zero is not something every XDMF reader accepts.
std::string data_item(const std::string& file, const std::string& set, size_t rows, size_t cols, bool integer) {
  std::ostringstream o;
  o << "<DataItem Dimensions=\"" << rows;
  if (cols > 0) o << ' ' << cols;
  o << "\" DataType=\"" << (integer ? "UInt" : "Float") << "\" Precision=\"" << (integer ? 4 : 8) << "\" Format=\"";
  if (rows == 0) o << "XML\"> </DataItem>";
  else o << "HDF\">" << file << ":/" << set << "</DataItem>";
  return o.str();
}

struct AttributeSpec {
  const char* name;
  size_t cols;  // 0: one value per element (a one-dimensional dataset)
  bool integer;
};

// The grid of one kind (discs, bonds, walls) in one frame.
std::string grid(const std::string& kind, const Frame& f) {
  const std::string file = frame_file(f.step);
  std::ostringstream o;
  o.precision(17);
  o << "    <Grid Name=\"" << kind << "_" << f.step << "\" GridType=\"Uniform\">\n      <Time Value=\"" << f.time << "\"/>\n";
  std::vector<AttributeSpec> attributes;
  const char* center = "Cell";
  if (kind == "discs") {
    o << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << f.discs << "\" NodesPerElement=\"1\">"
      << data_item(file, "discs/vertices", f.discs, 1, true) << "</Topology>\n"
      << "      <Geometry GeometryType=\"XY\">" << data_item(file, "discs/position", f.discs, 2, false) << "</Geometry>\n";
    attributes = {{"radius", 0, false},           {"velocity", 2, false},        {"angle", 0, false},
                  {"angular_velocity", 0, false}, {"stress_xx", 0, false},       {"stress_yy", 0, false},
                  {"stress_xy", 0, false},        {"broken_fraction", 0, false}, {"bonds", 0, true},
                  {"clump", 0, false}};
    center = "Node";
  } else if (kind == "bonds") {
    o << "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << f.bonds << "\" NodesPerElement=\"2\">"
      << data_item(file, "bonds/pairs", f.bonds, 2, true) << "</Topology>\n"
      << "      <Geometry GeometryType=\"XY\">" << data_item(file, "discs/position", f.discs, 2, false) << "</Geometry>\n";
    attributes = {{"state", 0, true}, {"mode", 0, true}};
  } else {
    o << "      <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << f.walls << "\" NodesPerElement=\"2\">"
      << data_item(file, "walls/lines", f.walls, 2, true) << "</Topology>\n"
      << "      <Geometry GeometryType=\"XY\">" << data_item(file, "walls/points", 2 * f.walls, 2, false) << "</Geometry>\n";
    attributes = {{"velocity", 2, false}, {"force", 2, false}, {"wall", 0, true}};
  }
  const size_t rows = kind == "discs" ? f.discs : kind == "bonds" ? f.bonds : f.walls;
  for (const AttributeSpec& a : attributes)
    o << "      <Attribute Name=\"" << a.name << "\" AttributeType=\"" << (a.cols ? "Vector" : "Scalar") << "\" Center=\""
      << center << "\">" << data_item(file, kind + "/" + a.name, rows, a.cols, a.integer) << "</Attribute>\n";
  o << "    </Grid>\n";
  return o.str();
}

class Xdmf final : public Recorder {
 public:
  Xdmf(uint64_t every, std::string folder) : every_(every), folder_(std::move(folder)) {}
  uint64_t interval() const override { return every_; }

  void begin(const RunContext& ctx) override {
    if (ctx.run_dir.empty()) return;
    dir_ = ctx.run_dir + "/" + folder_;
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) io_fail(dir_, "create the folder", ec.value());
    // Resuming keeps the frames the checkpoint counted; a frame written after it by the run that was
    // stopped is written again when the resumed run gets there. A fresh run starts an empty series.
    const auto it = ctx.resume_bytes.find(stream_name());
    const size_t keep = it == ctx.resume_bytes.end() ? 0 : size_t(it->second);
    std::vector<std::string> found;
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (is_frame_file(name)) found.push_back(name);
      else if (name.ends_with(".part") && (name.starts_with("step_") || name.ends_with(".xdmf.part")))
        std::filesystem::remove(e.path(), ec);
    }
    std::sort(found.begin(), found.end());  // the step has a fixed width: by name is by step
    if (found.size() < keep)
      throw ConfigError(dir_ + ": the checkpoint counts " + std::to_string(keep) + " xdmf frames but only " +
                        std::to_string(found.size()) + " are left: cannot resume this series (rerun the scenario)");
    for (size_t k = 0; k < found.size(); ++k) {
      if (k < keep) frames_.push_back(read_frame(dir_ + "/" + found[k]));
      else std::filesystem::remove(dir_ + "/" + found[k], ec);
    }
    write_indexes();
  }

  void record(const Simulation& sim, const std::string& phase, const Measures&) override {
    if (dir_.empty()) return;
    Frame f{sim.scene.step, sim.scene.time, sim.scene.particles.size(), 0, 0};
    write_frame(sim, phase, f);
    // The last state of a phase and the first of the next share a step: the later one (after the next
    // phase's modifiers) replaces it, so that no two grids of the series have the same time.
    if (!frames_.empty() && frames_.back().step == f.step) frames_.back() = f;
    else frames_.push_back(f);
    const size_t n = frames_.size();
    if ((n & (n - 1)) == 0 || phase != last_phase_) write_indexes();
    last_phase_ = phase;
  }

  void finish(const Simulation&) override {
    if (!dir_.empty()) write_indexes();
  }

  // The checkpoint keeps the number of frames written (the interface's `bytes`).
  std::string stream_name() const override { return "xdmf:" + folder_; }
  uint64_t stream_bytes() override { return frames_.size(); }

 private:
  static Frame read_frame(const std::string& path) {
    try {
      H5File h(path, false);
      return {uint64_t(h.attr_double("/", "step")), h.attr_double("/", "time"), size_t(h.attr_double("/", "discs")),
              size_t(h.attr_double("/", "bonds")), size_t(h.attr_double("/", "walls"))};
    } catch (const H5Error& e) {
      throw ConfigError(path + ": not a readable xdmf frame: " + e.what());
    }
  }

  void write_frame(const Simulation& sim, const std::string& phase, Frame& f) const {
    const Scene& s = sim.scene;
    const Particles& p = s.particles;
    const size_t n = p.size();
    // Each disc's stress: the Love–Weber average over its own contacts, σ = −(1/(π r² t)) Σ x_c ⊗ f_c with f_c
    // the force on the disc (compression positive, as the specimen's average in series.csv); xy is the
    // symmetric part.
    std::vector<double> sums;
    sim.contacts->sums(s, &sums);
    std::vector<double> sxx(n), syy(n), sxy(n);
    for (size_t i = 0; i < n; ++i) {
      const double v = std::numbers::pi * p.radius[i] * p.radius[i] * s.thickness;
      sxx[i] = sums[4 * i] / v;
      sxy[i] = 0.5 * (sums[4 * i + 1] + sums[4 * i + 2]) / v;
      syy[i] = sums[4 * i + 3] / v;
    }
    // The bonds ever installed: the intact ones in the contact store, the broken ones from the breaks (the
    // store forgets a broken bond once its discs separate).
    std::vector<uint32_t> pairs, state, mode, bonds_of(n, 0);
    std::vector<double> broken_of(n, 0.0);
    if (sim.contacts->has_bonds()) {
      const ContactProbe& probe = sim.contacts->probe();
      for (size_t c = 0; c < probe.pair_count(); ++c)
        if (probe.pair_status(c) == bonded) {
          const auto [i, j] = probe.pair_particles(c);
          pairs.insert(pairs.end(), {i, j});
          state.push_back(bond_intact);
          mode.push_back(uint32_t(BreakMode::none));
        }
      for (const BondEvent& e : sim.events) {
        pairs.insert(pairs.end(), {e.i, e.j});
        state.push_back(bond_broken);
        mode.push_back(uint32_t(e.mode));
        broken_of[e.i] += 1, broken_of[e.j] += 1;
      }
    }
    f.bonds = state.size();
    for (uint32_t i : pairs) ++bonds_of[i];
    std::vector<double> broken_fraction(n, 0.0);
    for (size_t i = 0; i < n; ++i)
      if (bonds_of[i] > 0) broken_fraction[i] = broken_of[i] / double(bonds_of[i]);
    std::vector<uint32_t> vertices(n);
    for (size_t i = 0; i < n; ++i) vertices[i] = uint32_t(i);
    // Each segment a cell of two points of its own, with its wall's velocity and force and the wall's index.
    std::vector<double> points, wall_velocity, wall_force;
    std::vector<uint32_t> lines, wall_of;
    for (uint32_t k = 0; k < s.walls.size(); ++k) {
      const Wall& w = s.walls[k];
      const std::vector<Vec2> line = wall_polyline(w, arc_segments);
      for (size_t q = 0; q + 1 < line.size(); ++q) {
        lines.insert(lines.end(), {uint32_t(points.size() / 2), uint32_t(points.size() / 2 + 1)});
        points.insert(points.end(), {line[q].x(), line[q].y(), line[q + 1].x(), line[q + 1].y()});
        wall_velocity.insert(wall_velocity.end(), {w.velocity.x(), w.velocity.y()});
        wall_force.insert(wall_force.end(), {w.force.x(), w.force.y()});
        wall_of.push_back(k);
      }
    }
    f.walls = wall_of.size();
    std::string wall_names;
    for (const Wall& w : s.walls) wall_names += (wall_names.empty() ? "" : "\n") + w.name;

    write_hdf5_whole(dir_ + "/" + frame_file(f.step), "an xdmf frame", [&](H5File& h) {
      h.attr("/", "step", double(f.step));
      h.attr("/", "time", f.time);
      h.attr("/", "phase", phase);
      h.attr("/", "discs", double(n));
      h.attr("/", "bonds", double(f.bonds));
      h.attr("/", "walls", double(f.walls));
      h.group("discs");
      h.write("discs/position", p.pos.data()->data(), n, 2);
      h.write("discs/vertices", vertices.data(), n, 1, true);
      h.write("discs/radius", p.radius.data(), n);
      h.write("discs/velocity", p.vel.data()->data(), n, 2);
      h.write("discs/angle", p.angle.data(), n);
      h.write("discs/angular_velocity", p.omega.data(), n);
      h.write("discs/stress_xx", sxx.data(), n);
      h.write("discs/stress_yy", syy.data(), n);
      h.write("discs/stress_xy", sxy.data(), n);
      h.write("discs/broken_fraction", broken_fraction.data(), n);
      h.write("discs/bonds", bonds_of.data(), n);
      // The rigid clump a disc is a member of (as a number, so ParaView colours by it), −1 for a free disc.
      const std::vector<double> clump_of(p.clump.begin(), p.clump.end());
      h.write("discs/clump", clump_of.data(), n);
      h.group("bonds");
      h.attr("bonds", "states", std::string("1 intact, 2 broken"));
      h.attr("bonds", "modes", "0 intact, " + break_mode_legend());
      h.write("bonds/pairs", pairs.data(), f.bonds, 2);
      h.write("bonds/state", state.data(), f.bonds);
      h.write("bonds/mode", mode.data(), f.bonds);
      h.group("walls");
      h.attr("walls", "names", wall_names);
      h.write("walls/points", points.data(), 2 * f.walls, 2);
      h.write("walls/lines", lines.data(), f.walls, 2);
      h.write("walls/velocity", wall_velocity.data(), f.walls, 2);
      h.write("walls/force", wall_force.data(), f.walls, 2);
      h.write("walls/wall", wall_of.data(), f.walls);
    });
  }

  // Rewritten whole: each index is always a complete document of the frames listed.
  void write_indexes() const {
    for (const char* kind : {"discs", "bonds", "walls"}) {
      std::string text = "<?xml version=\"1.0\"?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n  <Grid Name=\"" +
                         std::string(kind) + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const Frame& f : frames_) text += grid(kind, f);
      text += "  </Grid>\n  </Domain>\n</Xdmf>\n";
      write_whole(dir_ + "/" + kind + ".xdmf", text);
    }
  }

  uint64_t every_;
  std::string folder_, dir_;
  std::vector<Frame> frames_;
  std::string last_phase_;
};

}  // namespace

void register_xdmf(Catalog& c) {
  ParamTable t;
  t.integer("every", "steps between frames").def(int64_t(1000)).min(1);
  t.string("folder", "folder in the run folder for the frames and discs.xdmf, bonds.xdmf, walls.xdmf").def("xdmf");
  c.recorders.add({"xdmf", "discs, bonds and walls every N steps as HDF5 with XDMF indexes, for ParaView", t,
                   [](const Params& p, const BuildContext&) -> std::unique_ptr<Recorder> {
                     const std::string& folder = p.str("folder");
                     if (folder.empty() || folder == "." || folder == ".." || folder.find('/') != std::string::npos)
                       p.node("folder").fail("a folder name inside the run folder, without '/'");
                     return std::make_unique<Xdmf>(uint64_t(p.integer("every")), folder);
                   }});
}

}  // namespace rockdem
