// `voronoi_grains`: groups the discs into polygonal grains, the cells of a Poisson–Voronoi tessellation of the
// specimen (a grain-based model in the sense of Potyondy 2010). A disc belongs to the cell of the seed nearest
// its centre, which is exactly the Voronoi cell containing the centre, so no tessellation is built.
//
// Each disc's grain id goes to Particles::grain, and a `group_contact_law` block with `within: grain` gives the
// contacts between two discs of one grain their own parameters; the law under test acts on the grain
// boundaries. The grains are also coloured (Boost.Graph's greedy colouring, largest degree first) so that no two
// grains in contact share a colour, every colour a group `PREFIX_0`, `PREFIX_1`, … for pictures and filters;
// colours do not tell grains apart for a rule (two grains of one colour can touch across a gap wider than the
// contact tolerance the colouring used), grain ids do.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/sequential_vertex_coloring.hpp>

#include "components/analysis/homogeneity.hpp"
#include "framework/errors.hpp"
#include "framework/modifier.hpp"
#include "framework/random.hpp"
#include "framework/registry.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

namespace {

// The colour of every grain, none shared by two grains in contact; the number of colours used.
int colour_grains(size_t grains, const std::vector<std::pair<int, int>>& touching, std::vector<int>& colour) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
  Graph g(grains);
  for (const auto& [a, b] : touching) boost::add_edge(size_t(a), size_t(b), g);
  // Largest degree first: fewer colours than the natural order on tessellations.
  std::vector<size_t> order(grains);
  for (size_t k = 0; k < grains; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return boost::degree(a, g) > boost::degree(b, g); });
  std::vector<size_t> colour_of(grains);
  auto index = boost::get(boost::vertex_index, g);
  auto colour_map = boost::make_iterator_property_map(colour_of.begin(), index);
  auto order_map = boost::make_iterator_property_map(order.begin(), boost::identity_property_map());
  const int used = int(boost::sequential_vertex_coloring(g, order_map, colour_map));
  colour.assign(colour_of.begin(), colour_of.end());
  return used;
}

class VoronoiGrains final : public Modifier {
 public:
  VoronoiGrains(double grain_size, std::vector<uint64_t> bits, std::string prefix, uint64_t seed, bool rigid)
      : size_(grain_size), bits_(std::move(bits)), prefix_(std::move(prefix)), seed_(seed), rigid_(rigid) {}

  void apply(Simulation& sim) override {
    Particles& p = sim.scene.particles;
    const size_t n = p.size();
    if (n == 0) return;
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (size_t i = 0; i < n; ++i) lo = lo.cwiseMin(p.pos[i]), hi = hi.cwiseMax(p.pos[i]);
    // Seeds of a Poisson process: as many as cells of area π·d²/4 fit the specimen.
    const double area = (hi.x() - lo.x()) * (hi.y() - lo.y());
    const size_t cells = std::max<size_t>(2, size_t(std::lround(area / (M_PI * size_ * size_ / 4))));
    Random rng(seed_);
    std::vector<Vec2> seeds(cells);
    for (auto& s : seeds) s = Vec2(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    // Nearest seed through a bucket grid of cell size ~ the grain size, searched ring by ring.
    const double h = size_;
    const int nx = std::max(1, int(std::ceil((hi.x() - lo.x()) / h))), ny = std::max(1, int(std::ceil((hi.y() - lo.y()) / h)));
    std::vector<std::vector<int>> bucket(size_t(nx) * ny);
    auto cell_of = [&](const Vec2& x, int& cx, int& cy) {
      cx = std::clamp(int((x.x() - lo.x()) / h), 0, nx - 1);
      cy = std::clamp(int((x.y() - lo.y()) / h), 0, ny - 1);
    };
    for (size_t s = 0; s < cells; ++s) {
      int cx, cy;
      cell_of(seeds[s], cx, cy);
      bucket[size_t(cy) * nx + cx].push_back(int(s));
    }
    std::vector<int> grain(n, 0);
    for (size_t i = 0; i < n; ++i) {
      int cx, cy;
      cell_of(p.pos[i], cx, cy);
      double best = 1e300;
      int found = -1;
      for (int ring = 0; ring <= std::max(nx, ny); ++ring) {
        for (int y = cy - ring; y <= cy + ring; ++y)
          for (int x = cx - ring; x <= cx + ring; ++x) {
            if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
            if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring) continue;
            for (int s : bucket[size_t(y) * nx + x]) {
              const double d = (seeds[size_t(s)] - p.pos[i]).squaredNorm();
              if (d < best || (d == best && s < found)) best = d, found = s;
            }
          }
        // Every seed in a farther ring is at least ring·h away.
        if (found >= 0 && std::sqrt(best) <= ring * h) break;
      }
      grain[i] = found;
    }
    // Grains touch where two of their discs are in contact (within the bond installer's default tolerance).
    std::vector<Vec2> pos(p.pos.begin(), p.pos.end());
    std::vector<double> radius(p.radius.begin(), p.radius.end());
    std::vector<std::pair<int, int>> touching;
    size_t boundary_contacts = 0, contacts = 0;
    for (const auto& c : analysis::find_contacts(pos, radius, {}, analysis::contact_tolerance(0.01 * h))) {
      if (c.j < 0) continue;
      ++contacts;
      const int a = grain[c.i], b = grain[size_t(c.j)];
      if (a != b) touching.push_back({std::min(a, b), std::max(a, b)}), ++boundary_contacts;
    }
    std::sort(touching.begin(), touching.end());
    touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
    std::vector<int> colour;
    const int used = colour_grains(cells, touching, colour);
    if (used > int(bits_.size()))
      throw SimulationError("voronoi_grains: the grains need " + std::to_string(used) + " colours and only " +
                     std::to_string(bits_.size()) + " are allowed (raise `colours`)");
    for (size_t i = 0; i < n; ++i) {
      p.groups[i] |= bits_[size_t(colour[size_t(grain[i])])];
      p.grain[i] = grain[i];
    }
    ++sim.scene.groups_version;
    size_t rigid = 0;
    if (rigid_) {
      // The rigid-grain model: each grain of two or more discs one clump, so that nothing breaks inside a grain
      // and the bond installer finds only boundary contacts (pairs inside a clump are never candidates). A
      // grain's discs need not touch: it is one body by construction, its mass their areas'.
      if (!sim.scene.clumps.empty()) throw ConfigError("voronoi_grains: rigid grains need a specimen of free discs");
      if (sim.contacts->bond_counts().intact > 0) throw ConfigError("voronoi_grains: rigid grains must be made before the bond_installer");
      std::vector<std::vector<uint32_t>> members(cells);
      for (size_t i = 0; i < n; ++i) members[size_t(grain[i])].push_back(uint32_t(i));
      for (const auto& m : members) {
        if (m.size() < 2) continue;
        // The density the discs' own masses have, so that the grain weighs what its discs did.
        double mass = 0, volume = 0;
        for (uint32_t i : m) mass += p.mass[i], volume += M_PI * p.radius[i] * p.radius[i] * sim.scene.thickness;
        add_clump(p, sim.scene.clumps, m, mass / volume, sim.scene.thickness, 1e300);
        ++rigid;
      }
      sim.contacts->load(ContactStateBlock{}, false);
      sim.contacts->load(ContactStateBlock{}, true);
      sim.prepare();
      sim.begin_phase();
    }
    std::ostringstream os;
    os << "voronoi_grains: " << cells << " grains of mean size " << size_ << " m, " << used << " colours (" << prefix_
       << "_0…), " << boundary_contacts << " of " << contacts << " contacts on grain boundaries";
    if (rigid_) os << "; " << rigid << " grains made rigid clumps";
    sim.log.line(os.str());
  }
  std::string describe() const override { return "voronoi grains"; }

 private:
  double size_;
  std::vector<uint64_t> bits_;
  std::string prefix_;
  uint64_t seed_;
  bool rigid_;  // each grain a rigid clump
};

}  // namespace

void register_voronoi_grains(Catalog& c) {
  ParamTable t;
  t.number("grain_size", units::length, "mean grain diameter d: one Voronoi seed per π·d²/4 of the specimen").above(0);
  t.string("prefix", "the groups are PREFIX_0 … PREFIX_{colours−1}, one per colour").def("grain");
  t.integer("colours", "groups made (the colouring must fit; planar maps need at most 6)").def(int64_t(6)).min(2).max(16);
  t.boolean("rigid", "each grain one rigid clump of its discs (a rigid-grain model: bonds only on grain boundaries)").def(false);
  c.modifiers.add({"voronoi_grains", "groups discs into Voronoi grains, coloured so that a group block acts inside grains only", t,
                   [](const Params& p, const BuildContext& ctx) -> std::unique_ptr<Modifier> {
                     std::vector<uint64_t> bits;
                     const std::string prefix = p.str("prefix");
                     for (int64_t k = 0; k < p.integer("colours"); ++k) {
                       const std::string name = prefix + "_" + std::to_string(k);
                       ctx.groups_filled->push_back(name);
                       bits.push_back(ctx.group_bit(name, p.node("prefix")));
                     }
                     return std::make_unique<VoronoiGrains>(p.num("grain_size"), bits, prefix, ctx.seed * 1000003ull + 41, p.flag("rigid"));
                   }});
}

}  // namespace rockdem
