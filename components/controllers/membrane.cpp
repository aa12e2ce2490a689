// `membrane`: a flexible lateral boundary. The outermost disc of each horizontal slice on each free side
// forms a chain that carries the confining pressure: each gets σ3·h·t inward, h the slice height, so the chain
// follows the specimen as it bulges or shears instead of forcing the straight sides of rigid walls onto it.
// The chain is found again every few steps as the specimen deforms.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "framework/errors.hpp"
#include "framework/measure.hpp"
#include "framework/controller.hpp"
#include "framework/registry.hpp"

namespace rockdem {

namespace {

class Membrane final : public Controller {
 public:
  Membrane(double stress, double slice_factor, uint64_t every)
      : stress_(stress), slice_factor_(slice_factor), every_(every) {}

  void begin(Scene& scene) override {
    if (scene.box.has_sides()) throw ConfigError("membrane: the specimen still has side walls; remove them first (remove_walls)");
    const Particles& p = scene.particles;
    double mean_r = 0;
    for (double r : p.radius) mean_r += r;
    slice_ = slice_factor_ * 2 * mean_r / double(std::max<size_t>(1, p.size()));
    counter_ = 0;
  }
  // The chain is found on the same steps after a resume as in an uninterrupted run.
  void resume(Scene& scene, const std::vector<double>& saved) override {
    begin(scene);
    if (!saved.empty()) counter_ = uint64_t(saved[0]);
    if (counter_ % every_ != 0) find_chain(scene);
  }
  std::vector<double> state() const override { return {double(counter_)}; }
  void apply(Scene& scene) override {
    if (counter_++ % every_ == 0) find_chain(scene);
    Particles& p = scene.particles;
    for (const Link& l : chain_) p.force[l.particle].x() += l.force;
  }
  void end(Scene&) override { chain_.clear(); }
  bool set(const std::string& what, double value) override {
    if (what != "stress") return false;
    if (!(value > 0) || !std::isfinite(value)) throw std::invalid_argument("membrane stress must be > 0 Pa");
    stress_ = value;
    counter_ = 0;  // the chain's forces are recomputed with the new pressure at the next step
    return true;
  }
  void annotate(const Scene&, Measures& m) const override {
    m.stress_left = m.stress_right = m.lateral_stress = stress_;
    m.deviator = m.axial_stress - m.lateral_stress;
    m.load = m.deviator;
  }
  std::string kind() const override { return "membrane"; }
  std::string describe() const override {
    std::ostringstream os;
    os << "membrane at " << stress_ << " Pa (chain of " << chain_.size() << " boundary discs, slices " << slice_ << " m)";
    return os.str();
  }

 private:
  struct Link {
    uint32_t particle;
    double force;  // along x, inward
  };
  // Slices span the particles' vertical extent (or the platens'); the extreme disc of each slice on each side
  // takes the pressure on the slice's height, so the chain's total force is exactly σ3·H·t per side.
  void find_chain(const Scene& scene) {
    const Particles& p = scene.particles;
    chain_.clear();
    if (p.size() == 0) return;
    double lo = 1e300, hi = -1e300;
    for (size_t i = 0; i < p.size(); ++i) lo = std::min(lo, p.pos[i].y() - p.radius[i]), hi = std::max(hi, p.pos[i].y() + p.radius[i]);
    if (scene.box.has_platens()) lo = face_point(scene.walls[scene.box.bottom]).y(), hi = face_point(scene.walls[scene.box.top]).y();
    const size_t n = std::max<size_t>(1, size_t(std::ceil((hi - lo) / slice_)));
    const double h = (hi - lo) / double(n);
    std::vector<int64_t> left(n, -1), right(n, -1);
    for (uint32_t i = 0; i < p.size(); ++i) {
      const double y = p.pos[i].y();
      if (y < lo || y > hi) continue;
      const size_t k = std::min(n - 1, size_t((y - lo) / h));
      if (left[k] < 0 || p.pos[i].x() - p.radius[i] < p.pos[left[k]].x() - p.radius[left[k]]) left[k] = i;
      if (right[k] < 0 || p.pos[i].x() + p.radius[i] > p.pos[right[k]].x() + p.radius[right[k]]) right[k] = i;
    }
    const double f = stress_ * h * scene.thickness;
    for (size_t k = 0; k < n; ++k) {
      if (left[k] >= 0) chain_.push_back({uint32_t(left[k]), f});
      if (right[k] >= 0) chain_.push_back({uint32_t(right[k]), -f});
    }
  }

  double stress_, slice_factor_, slice_ = 0;
  uint64_t every_, counter_ = 0;
  std::vector<Link> chain_;
};

}  // namespace

void register_membrane(Catalog& c) {
  ParamTable t;
  t.number("stress", units::stress, "confining pressure σ3 on the free sides").above(0);
  t.number("slice", units::none, "slice height in mean particle diameters (one chain disc per slice and side)").def(1.0).above(0);
  t.integer("every", "steps between searches for the boundary chain").def(int64_t(10)).min(1);
  ControllerInfo info;
  info.settings.number("stress", units::stress, "the confining pressure σ3 on the free sides").above(0);
  c.controllers.add({"membrane", "flexible lateral boundary: the outermost discs carry the confining pressure", t,
                     [](const Params& p, const BuildContext&) -> std::unique_ptr<Controller> {
                       return std::make_unique<Membrane>(p.num("stress"), p.num("slice"), uint64_t(p.integer("every")));
                     },
                     info});
}

}  // namespace rockdem
