// `from_file`: particles read from a text or CSV file of x, y, r, and optionally their velocities vx, vy and
// omega (other columns named and ignored), so that a packing made elsewhere — or shared with another code,
// or a state to start an impact from — can be run as it is.
#include <cmath>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/packer.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

struct Disc {
  double x, y, r;
  double vx = 0, vy = 0, omega = 0;
};

class FromFile final : public Packer {
 public:
  FromFile(std::vector<Disc> discs, std::string walls, std::optional<double> box[4])
      : discs_(std::move(discs)), walls_(std::move(walls)) {
    for (int k = 0; k < 4; ++k) box_[k] = box[k];
  }

  void pack(Simulation& sim, const BuildContext& ctx, Progress*) override {
    Particles& p = sim.scene.particles;
    for (const Disc& d : discs_) {
      p.add(Vec2(d.x, d.y), d.r);
      p.vel.back() = Vec2(d.vx, d.vy);
      p.omega.back() = d.omega;
    }
    assign_masses(p, ctx.material, ctx.thickness);
    if (walls_ != "none") {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (const Disc& d : discs_) {
        lo[0] = std::min(lo[0], d.x - d.r);
        lo[1] = std::min(lo[1], d.y - d.r);
        hi[0] = std::max(hi[0], d.x + d.r);
        hi[1] = std::max(hi[1], d.y + d.r);
      }
      double x0 = box_[0].value_or(lo[0]), x1 = box_[1].value_or(hi[0]);
      double y0 = box_[2].value_or(lo[1]), y1 = box_[3].value_or(hi[1]);
      sim.scene.walls = make_box(x0, x1, y0, y1, 0.2 * std::max(x1 - x0, y1 - y0));
      if (walls_ == "platens") sim.scene.walls.erase(sim.scene.walls.begin(), sim.scene.walls.begin() + 2);
    }
  }
  std::string describe() const override { return std::to_string(discs_.size()) + " discs from file"; }
  std::vector<std::string> wall_names() const override {
    if (walls_ == "none") return {};
    if (walls_ == "platens") return {"bottom", "top"};
    return {"left", "right", "bottom", "top"};
  }

 private:
  std::vector<Disc> discs_;
  std::string walls_;
  std::optional<double> box_[4];
};

std::vector<Disc> read_discs(const Params& p, const BuildContext& ctx) {
  const ConfigNode where = p.node("file");
  std::string name = p.str("file");
  std::string path = (name.starts_with("/") || ctx.scenario_dir.empty()) ? name : ctx.scenario_dir + "/" + name;
  std::ifstream in(path);
  if (!in) where.fail("cannot open particle file '" + path + "'");
  std::vector<std::string> columns = p.list("columns");
  const double scale = p.num("length_unit"), vscale = p.num("velocity_unit"), wscale = p.num("angular_velocity_unit");
  auto index_of = [&](const std::string& c) {
    for (size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == c) return int(k);
    return -1;
  };
  int ix = index_of("x"), iy = index_of("y"), ir = index_of("r");
  int ivx = index_of("vx"), ivy = index_of("vy"), iw = index_of("omega");
  if (ix < 0 || iy < 0 || ir < 0) p.node("columns").fail("the columns must include x, y and r");
  std::vector<Disc> out;
  std::string line;
  int lineno = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    std::vector<double> values;
    bool numeric = true;
    for (const auto& t : tokens) {
      char* end = nullptr;
      double v = std::strtod(t.c_str(), &end);
      if (end == t.c_str() || *end != '\0') numeric = false;
      values.push_back(v);
    }
    if (!numeric && !header_seen && out.empty()) {  // a CSV header names the columns
      columns = tokens;
      ix = index_of("x"), iy = index_of("y"), ir = index_of("r");
      ivx = index_of("vx"), ivy = index_of("vy"), iw = index_of("omega");
      if (ix < 0 || iy < 0 || ir < 0)
        throw ConfigError(path + ":" + std::to_string(lineno) + ": header must name columns x, y and r");
      header_seen = true;
      continue;
    }
    if (!numeric || values.size() < columns.size())
      throw ConfigError(path + ":" + std::to_string(lineno) + ": expected " + std::to_string(columns.size()) +
                        " numbers (columns " + [&] {
                          std::string s;
                          for (auto& c : columns) s += (s.empty() ? "" : " ") + c;
                          return s;
                        }() + ")");
    Disc d{values[ix] * scale, values[iy] * scale, values[ir] * scale};
    if (ivx >= 0) d.vx = values[ivx] * vscale;
    if (ivy >= 0) d.vy = values[ivy] * vscale;
    if (iw >= 0) d.omega = values[iw] * wscale;
    if (!(d.r > 0) || !std::isfinite(d.x) || !std::isfinite(d.y))
      throw ConfigError(path + ":" + std::to_string(lineno) + ": radius must be positive and positions finite");
    if (!std::isfinite(d.vx) || !std::isfinite(d.vy) || !std::isfinite(d.omega))
      throw ConfigError(path + ":" + std::to_string(lineno) + ": velocities must be finite");
    out.push_back(d);
  }
  if (out.empty()) where.fail("particle file '" + path + "' holds no particles");
  return out;
}

}  // namespace

void register_from_file(Catalog& c) {
  ParamTable t;
  t.string("file", "text or CSV file, one particle per line (relative to the scenario's folder)");
  t.string_list("columns", "column names; x, y, r and the optional vx, vy, omega are used, others ignored (a CSV header overrides)").def_list({"x", "y", "r"});
  t.number("length_unit", units::length, "length of one unit in the file").def(1.0).above(0);
  t.number("velocity_unit", units::velocity, "velocity of one unit in the file's vx and vy columns").def(1.0).above(0);
  t.number("angular_velocity_unit", units::angular_velocity, "angular velocity of one unit in the file's omega column (counter-clockwise)").def(1.0).above(0);
  t.choice("walls", {"box", "platens", "none"}, "box: four walls around the particles (or the bounds given); platens: bottom and top only").def("box");
  t.number("x_min", units::length, "left wall position (default: particle extent)").optional();
  t.number("x_max", units::length, "right wall position").optional();
  t.number("y_min", units::length, "bottom wall position").optional();
  t.number("y_max", units::length, "top wall position").optional();
  c.packers.add({"from_file", "particles from a file of x, y, r (and vx, vy, omega)", t,
                 [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Packer> {
                   std::optional<double> box[4];
                   const char* keys[4] = {"x_min", "x_max", "y_min", "y_max"};
                   for (int k = 0; k < 4; ++k)
                     if (p.has(keys[k])) box[k] = p.num(keys[k]);
                   if (box[0] && box[1] && !(*box[1] > *box[0])) p.node("x_max").fail("x_max must be greater than x_min (an empty box)");
                   if (box[2] && box[3] && !(*box[3] > *box[2])) p.node("y_max").fail("y_max must be greater than y_min (an empty box)");
                   return std::make_unique<FromFile>(read_discs(p, ctx), p.str("walls"), box);
                 }});
}

}  // namespace rockdem
