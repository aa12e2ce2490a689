// The rules implemented here, and the angles they use, are stated for users in components/analysis/CRACKS.md;
// a change to a rule belongs in both places.
#include "components/analysis/cracks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/pending/disjoint_sets.hpp>

namespace rockdem::analysis {

bool is_tensile(const MicroCrack& m) {
  if (m.mode == BreakMode::tension || m.mode == BreakMode::rolling) return true;
  return (m.mode == BreakMode::shear || m.mode == BreakMode::combined) && m.normal_force < 0;
}

namespace {

// `none` is neither: it marks an unbroken bond and should not be in a break log, so it counts in no share.
bool is_shear(const MicroCrack& m) { return m.mode != BreakMode::none && !is_tensile(m); }

constexpr double degrees_per_radian = 180 / std::numbers::pi;
// Our windows, not the literature's (CRACKS.md): a flaw this close to normal to σ1 has no upper or lower tip,
// and a secondary crack this close to the flaw's line continues it.
constexpr double wing_horizontal_window = 5;  // degrees
constexpr double coplanar_window = 15;        // degrees
// The early direction of a crack: its first micro-cracks, enough of them that one stray break cannot turn it.
constexpr double early_share = 0.3;
constexpr size_t early_minimum = 3;
// Path bins: two micro-cracks long, so that the zigzag of a crack through the discs averages out, but never
// more than twenty along the crack, so that a curved crack keeps its bend.
constexpr double bin_sizes = 2;
constexpr double bins_at_most = 20;

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

// Connected components of `g`: the component of every vertex and their number. Boost numbers them by their
// lowest vertex, so components come in the order of their first micro-crack (or disc).
std::vector<int> components_of(const Graph& g, int& count) {
  std::vector<int> component(boost::num_vertices(g));
  count = component.empty() ? 0
                            : int(boost::connected_components(
                                  g, boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, g))));
  return component;
}

// Every pair (later, earlier) of linked micro-crack indices, in the order of the later one: a disc in common, or
// points closer than the link distance. Only earlier breaks are searched, so each link is found once and the
// time-ordered coalescence can replay them as they happened. Near points come from a grid of cells no smaller
// than the link distance, where the 3 × 3 cells around a point hold every point within reach.
std::vector<std::pair<size_t, size_t>> links(const std::vector<MicroCrack>& micro, double link_distance) {
  struct Cell {
    int64_t x, y;
    bool operator==(const Cell&) const = default;
  };
  struct CellHash {
    size_t operator()(const Cell& c) const { return std::hash<uint64_t>()(uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(c.y)); }
  };
  // A cell size of zero would divide by zero; one far below any disc only makes the grid sparse.
  const double h = std::max(link_distance, 1e-12);
  // Far from the origin a fine grid's cell index would overflow; clamped cells only merge, never miss.
  auto index = [h](double v) { return int64_t(std::clamp(std::floor(v / h), -4e18, 4e18)); };
  std::unordered_map<Cell, std::vector<size_t>, CellHash> grid;
  std::unordered_map<uint32_t, std::vector<size_t>> on_disc;
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t k = 0; k < micro.size(); ++k) {
    const MicroCrack& m = micro[k];
    const size_t first = out.size();
    const size_t discs = m.i == m.j ? 1 : 2;
    for (size_t d = 0; d < discs; ++d) {
      std::vector<size_t>& earlier = on_disc[d == 0 ? m.i : m.j];
      for (size_t e : earlier) out.push_back({k, e});
      earlier.push_back(k);
    }
    if (link_distance > 0) {
      const Cell c{index(m.point.x()), index(m.point.y())};
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          auto it = grid.find(Cell{c.x + dx, c.y + dy});
          if (it == grid.end()) continue;
          for (size_t e : it->second)
            if ((micro[e].point - m.point).squaredNorm() < link_distance * link_distance) out.push_back({k, e});
        }
      grid[c].push_back(k);
    }
    // A pair that shares a disc and is also near is one link.
    std::sort(out.begin() + long(first), out.end());
    out.erase(std::unique(out.begin() + long(first), out.end()), out.end());
  }
  return out;
}

Vec2 centroid(const std::vector<Vec2>& points) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : points) c += p;
  return points.empty() ? c : Vec2(c / double(points.size()));
}

// The major axis of the points' covariance (PCA), none when the points coincide: to 1e-12 of the scale, so
// that the rounding of a centroid of identical points does not invent a direction. For a symmetric 2 × 2
// matrix [[a, b], [b, c]] the major eigenvector is at ½·atan2(2b, a − c), so no eigen-solver is needed.
std::optional<Vec2> major_axis(const std::vector<Vec2>& points, const Vec2& mean, double scale) {
  double a = 0, b = 0, c = 0, spread = 0;
  for (const Vec2& p : points) {
    const Vec2 d = p - mean;
    a += d.x() * d.x(), b += d.x() * d.y(), c += d.y() * d.y();
    spread = std::max(spread, d.norm());
  }
  if (spread <= 1e-12 * scale) return std::nullopt;
  const double theta = 0.5 * std::atan2(2 * b, a - c);
  return Vec2(std::cos(theta), std::sin(theta));
}

// Where the points give no direction, the broken bonds do: each lies along perp(normal). A direction and its
// opposite are one axis, so the angles are averaged doubled (±d both give 2φ) and halved back.
Vec2 mean_bond_direction(const std::vector<MicroCrack>& micro, const std::vector<size_t>& members) {
  double c = 0, s = 0;
  for (size_t k : members) {
    const Vec2 d = perp(micro[k].normal);
    if (d.squaredNorm() == 0) continue;
    const double phi = std::atan2(d.y(), d.x());
    c += std::cos(2 * phi), s += std::sin(2 * phi);
  }
  if (c == 0 && s == 0) return Vec2(1, 0);  // no normals, or ones that cancel: any axis is as good
  const double phi = 0.5 * std::atan2(s, c);
  return Vec2(std::cos(phi), std::sin(phi));
}

// Acute angle between two axes, degrees in [0, 90].
double acute_angle(const Vec2& a, const Vec2& b) {
  const double c = std::abs(a.dot(b)) / (a.norm() * b.norm());
  return std::acos(std::min(1.0, c)) * degrees_per_radian;
}

// Degrees from +x in [0, 180): an axis and its opposite have one orientation.
double orientation_of(const Vec2& axis) {
  double d = std::fmod(std::atan2(axis.y(), axis.x()) * degrees_per_radian + 360, 180);
  if (d >= 180 || d < 0) d = 0;
  return d;
}

// The path: the points binned along the axis, one vertex per bin at the centroid of its points, so the path
// follows the crack's bends and not the scatter of single breaks across it.
std::vector<Vec2> path_along(const std::vector<Vec2>& points, const Vec2& mean, const Vec2& axis, double mean_size) {
  std::vector<std::pair<double, size_t>> along;
  for (size_t k = 0; k < points.size(); ++k) along.push_back({(points[k] - mean).dot(axis), k});
  std::sort(along.begin(), along.end());
  const double lo = along.front().first, hi = along.back().first, span = hi - lo;
  const double bin = std::max(bin_sizes * mean_size, span / bins_at_most);
  const size_t bins = bin > 0 ? std::max<size_t>(1, size_t(std::ceil(span / bin))) : 1;
  if (bins == 1) return {mean + lo * axis, mean + hi * axis};
  std::vector<Vec2> sum(bins, Vec2::Zero());
  std::vector<size_t> count(bins, 0);
  for (const auto& [t, k] : along) {
    const size_t b = std::min(bins - 1, size_t((t - lo) / bin));
    sum[b] += points[k], ++count[b];
  }
  std::vector<Vec2> path;
  for (size_t b = 0; b < bins; ++b)
    if (count[b] > 0) path.push_back(sum[b] / double(count[b]));
  return path;
}

std::string mode_of(const std::vector<MicroCrack>& micro, const std::vector<size_t>& members, double tensile_share,
                    double shear_share, const CrackOptions& o) {
  if (tensile_share >= o.tensile_above) return "tensile";
  if (shear_share >= o.shear_above) return "shear";
  // Which kind came first: the mean time-order index of each kind's breaks. A kind with no breaks (only when
  // `none` breaks dilute the shares) came after the other.
  double tensile_index = 0, shear_index = 0;
  size_t tensile = 0, shear = 0;
  for (size_t k : members) {
    if (is_tensile(micro[k])) tensile_index += double(k), ++tensile;
    else if (is_shear(micro[k])) shear_index += double(k), ++shear;
  }
  if (tensile == 0) return "shear-tensile";
  if (shear == 0) return "tensile-shear";
  return tensile_index / double(tensile) < shear_index / double(shear) ? "tensile-shear" : "shear-tensile";
}

// Where the crack started: at a tip (the nearest tip of any flaw whose zone holds it, Flaw::in_tip_zone), on a
// flaw's face (the nearest flaw within the touch distance), or away from every flaw.
void locate_origin(Crack& c, const std::vector<Flaw>& flaws, const CrackOptions& o) {
  c.origin_flaw = c.origin_tip = -1;
  double nearest_tip = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < flaws.size(); ++f)
    for (int t = 0; t < 2; ++t) {
      const double d = flaws[f].distance_to_tip(t, c.start_point);
      if (flaws[f].in_tip_zone(t, c.start_point, o.tip_radius) && d < nearest_tip) nearest_tip = d, c.origin_flaw = int(f), c.origin_tip = t;
    }
  if (c.origin_flaw >= 0) {
    c.origin = "tip";
    return;
  }
  c.origin_flaw = c.origin_tip = -1;
  double nearest_face = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < flaws.size(); ++f) {
    const double d = flaws[f].distance(c.start_point);
    if (d <= o.touch_distance && d < nearest_face) nearest_face = d, c.origin_flaw = int(f);
  }
  c.origin = c.origin_flaw >= 0 ? "face" : "far-field";
}

// Park & Bobet's (2009) names for cracks from a flaw's tip; the windows are ours (CRACKS.md).
std::string type_of(const Crack& c, const std::vector<MicroCrack>& micro, const std::vector<Flaw>& flaws,
                    const std::vector<Vec2>& points, const Vec2& axis, const Vec2& mean, const Vec2& loading) {
  const std::string family = c.mode == "tensile" ? "tensile" : c.mode == "shear" ? "shear" : "mixed";
  if (c.origin != "tip") return c.origin + " " + family;
  const Flaw& flaw = flaws[size_t(c.origin_flaw)];
  if (family == "tensile") {
    // A wing grows from a tip toward the side of σ1 that tip is on: up from the upper tip, down from the lower.
    const bool across_load = std::abs(flaw.direction().dot(loading)) < std::sin(wing_horizontal_window / degrees_per_radian);
    const double growth = (mean - c.start_point).dot(loading);
    const double side = (flaw.tip(c.origin_tip) - flaw.centre).dot(loading);
    return across_load || growth * side > 0 ? "wing" : "anti-wing";
  }
  // Whether a secondary crack continues the flaw shows in how it left the tip, before it curved.
  const size_t early = std::min(points.size(), std::max(early_minimum, size_t(std::ceil(early_share * double(points.size())))));
  Vec2 direction = axis;
  if (early >= early_minimum) {
    const std::vector<Vec2> first(points.begin(), points.begin() + long(early));
    const Vec2 m = centroid(first);
    double size = 0;
    for (size_t n = 0; n < early; ++n) size += micro[c.members[n]].size / double(early);
    if (auto e = major_axis(first, m, m.norm() + size)) direction = *e;
  }
  return acute_angle(direction, flaw.direction()) <= coplanar_window ? "coplanar secondary" : "oblique secondary";
}

// Everything about one macro-crack but its id.
Crack describe(const std::vector<size_t>& members, const std::vector<MicroCrack>& micro,
               const std::vector<std::vector<int>>& touches, const std::vector<Flaw>& flaws, const CrackOptions& o,
               const Vec2& loading) {
  Crack c;
  c.members = members;
  const MicroCrack& first = micro[members.front()];
  c.start_step = first.step;
  c.start_stress = first.stress;
  std::vector<Vec2> points;
  double mean_size = 0;
  size_t tensile = 0, shear = 0;
  for (size_t k : members) {
    points.push_back(micro[k].point);
    mean_size += micro[k].size / double(members.size());
    tensile += is_tensile(micro[k]), shear += is_shear(micro[k]);
  }
  const size_t initiation = std::clamp<size_t>(o.initiation_count, 1, points.size());
  c.start_point = centroid(std::vector<Vec2>(points.begin(), points.begin() + long(initiation)));
  const Vec2 mean = centroid(points);
  Vec2 axis = major_axis(points, mean, mean.norm() + mean_size).value_or(mean_bond_direction(micro, members));
  if (axis.y() < 0 || (axis.y() == 0 && axis.x() < 0)) axis = -axis;  // the path runs the way `orientation` points
  c.orientation = orientation_of(axis);
  c.angle_to_loading = acute_angle(axis, loading);
  c.path = path_along(points, mean, axis, mean_size);
  for (size_t s = 1; s < c.path.size(); ++s) c.length += (c.path[s] - c.path[s - 1]).norm();
  c.length = std::max(c.length, mean_size);
  c.tensile_share = double(tensile) / double(members.size());
  c.shear_share = double(shear) / double(members.size());
  c.mode = mode_of(micro, members, c.tensile_share, c.shear_share, o);
  for (size_t k : members) c.flaws_touched.insert(c.flaws_touched.end(), touches[k].begin(), touches[k].end());
  std::sort(c.flaws_touched.begin(), c.flaws_touched.end());
  c.flaws_touched.erase(std::unique(c.flaws_touched.begin(), c.flaws_touched.end()), c.flaws_touched.end());
  locate_origin(c, flaws, o);
  c.type = type_of(c, micro, flaws, points, axis, mean, loading);
  return c;
}

// Replays the breaks in time order on a union-find of micro-crack and flaw nodes: a flaw's node joins the set of
// every break that touches it, so two flaws have coalesced at the first break after which one set holds both.
// Unlike the macro-cracks, these sets do join through a flaw: a crack from A's tip and one from A's face meet
// in A.
std::vector<Coalescence> coalescences(const std::vector<MicroCrack>& micro, const std::vector<Flaw>& flaws,
                                      const CrackOptions& o, const std::vector<std::pair<size_t, size_t>>& linked,
                                      const std::vector<std::vector<int>>& touches, const std::vector<int>& crack_of) {
  const size_t n = micro.size(), nodes = n + flaws.size();
  std::vector<size_t> rank(nodes), parent(nodes);
  boost::disjoint_sets<size_t*, size_t*> sets(rank.data(), parent.data());
  struct Members {
    size_t breaks = 0, tensile = 0, shear = 0;
    std::vector<int> flaws;
  };
  std::vector<Members> of_root(nodes);  // valid at the roots only
  for (size_t v = 0; v < nodes; ++v) sets.make_set(v);
  for (size_t f = 0; f < flaws.size(); ++f) of_root[n + f].flaws = {int(f)};
  // Every set's breaks that touch a flaw are in the flaw's set, so "the joining set reaches this flaw at a tip"
  // is "some break so far touched it near a tip".
  std::vector<bool> reached_at_tip(flaws.size(), false);
  std::vector<std::pair<int, int>> joined;
  auto join = [&](size_t a, size_t b) {
    const size_t ra = sets.find_set(a), rb = sets.find_set(b);
    if (ra == rb) return;
    for (int fa : of_root[ra].flaws)
      for (int fb : of_root[rb].flaws) joined.push_back(std::minmax(fa, fb));
    sets.link(ra, rb);
    const size_t root = sets.find_set(ra), other = root == ra ? rb : ra;
    Members& into = of_root[root];
    Members& from = of_root[other];
    into.breaks += from.breaks, into.tensile += from.tensile, into.shear += from.shear;
    into.flaws.insert(into.flaws.end(), from.flaws.begin(), from.flaws.end());
    from = Members{};
  };
  std::vector<Coalescence> out;
  size_t next_link = 0;
  for (size_t k = 0; k < n; ++k) {
    of_root[k] = Members{1, size_t(is_tensile(micro[k])), size_t(is_shear(micro[k])), {}};
    joined.clear();
    for (; next_link < linked.size() && linked[next_link].first == k; ++next_link) join(k, linked[next_link].second);
    for (int f : touches[k]) {
      const Flaw& flaw = flaws[size_t(f)];
      for (int t = 0; t < 2; ++t)
        if (flaw.in_tip_zone(t, micro[k].point, o.tip_radius)) reached_at_tip[size_t(f)] = true;
      join(k, n + size_t(f));
    }
    std::sort(joined.begin(), joined.end());
    const Members& set = of_root[sets.find_set(k)];
    for (const auto& [a, b] : joined) {
      Coalescence c;
      c.flaw_a = a, c.flaw_b = b;
      c.step = micro[k].step, c.stress = micro[k].stress;
      c.crack = crack_of[k];
      const double tensile = double(set.tensile) / double(set.breaks), shear = double(set.shear) / double(set.breaks);
      c.mode = tensile >= o.tensile_above ? "tensile" : shear >= o.shear_above ? "shear" : "mixed";
      const int tips = int(reached_at_tip[size_t(a)]) + int(reached_at_tip[size_t(b)]);
      c.geometry = tips == 2 ? "tip-tip" : tips == 1 ? "tip-face" : "face-face";
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

CrackReport analyse_cracks(const std::vector<MicroCrack>& micro, const std::vector<Flaw>& flaws, const CrackOptions& o) {
  for (size_t k = 0; k < micro.size(); ++k) {
    if (k > 0 && micro[k].step < micro[k - 1].step)
      throw std::invalid_argument("analyse_cracks: micro-crack " + std::to_string(k) + " is earlier than the one before it");
    if (!micro[k].point.allFinite()) throw std::invalid_argument("analyse_cracks: micro-crack " + std::to_string(k) + " has no point");
  }
  if (!(o.link_distance >= 0) || !std::isfinite(o.link_distance))
    throw std::invalid_argument("analyse_cracks: the link distance must be finite and not negative");
  if (!(o.loading_axis.norm() > 0)) throw std::invalid_argument("analyse_cracks: the loading axis has no direction");
  const Vec2 loading = o.loading_axis.normalized();
  const size_t n = micro.size();

  const std::vector<std::pair<size_t, size_t>> linked = links(micro, o.link_distance);
  Graph g(n);
  for (const auto& [later, earlier] : linked) boost::add_edge(later, earlier, g);
  int count = 0;
  const std::vector<int> component = components_of(g, count);
  std::vector<std::vector<size_t>> groups(static_cast<size_t>(count));
  for (size_t k = 0; k < n; ++k) groups[size_t(component[k])].push_back(k);  // k ascends: members in time order

  std::vector<std::vector<int>> touches(n);
  for (size_t k = 0; k < n; ++k)
    for (size_t f = 0; f < flaws.size(); ++f)
      if (flaws[f].distance(micro[k].point) <= o.touch_distance) touches[k].push_back(int(f));

  CrackReport r;
  r.crack_of.assign(n, 0);
  for (const std::vector<size_t>& members : groups) {
    if (members.size() < o.min_size) ++r.clusters;
    else r.cracks.push_back(describe(members, micro, touches, flaws, o, loading));
  }
  std::sort(r.cracks.begin(), r.cracks.end(), [](const Crack& a, const Crack& b) {
    return a.start_step != b.start_step ? a.start_step < b.start_step : a.members.front() < b.members.front();
  });
  for (size_t c = 0; c < r.cracks.size(); ++c) {
    r.cracks[c].id = int(c) + 1;
    for (size_t k : r.cracks[c].members) r.crack_of[k] = r.cracks[c].id;
  }
  r.coalescences = coalescences(micro, flaws, o, linked, touches, r.crack_of);
  return r;
}

std::vector<Fragment> fragments(size_t n, const std::vector<std::pair<uint32_t, uint32_t>>& intact_bonds,
                                const std::vector<double>& area) {
  if (area.size() != n) throw std::invalid_argument("fragments: " + std::to_string(area.size()) + " areas for " + std::to_string(n) + " discs");
  Graph g(n);
  for (const auto& [a, b] : intact_bonds) {
    if (a >= n || b >= n) throw std::invalid_argument("fragments: a bond names disc " + std::to_string(std::max(a, b)) + " of " + std::to_string(n));
    boost::add_edge(a, b, g);
  }
  int count = 0;
  const std::vector<int> component = components_of(g, count);
  struct Piece {
    Fragment fragment;
    size_t first_disc;
  };
  std::vector<Piece> pieces(size_t(count), Piece{{}, n});
  for (size_t i = 0; i < n; ++i) {
    Piece& p = pieces[size_t(component[i])];
    ++p.fragment.discs, p.fragment.area += area[i], p.first_disc = std::min(p.first_disc, i);
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    return a.fragment.area != b.fragment.area ? a.fragment.area > b.fragment.area : a.first_disc < b.first_disc;
  });
  std::vector<Fragment> out;
  for (const Piece& p : pieces) out.push_back(p.fragment);
  return out;
}

}  // namespace rockdem::analysis
