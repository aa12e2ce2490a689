#pragma once
// What a run measures at a record or check step: boundary strains and stresses, the average stress tensor
// from contacts, coordination, energies and the unbalanced-force ratio.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/simulation.hpp"

namespace rockdem {

struct Bounds {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
};

// The state strains are measured from. A free side (no wall) is followed through the discs that formed it
// at the reference: the outermost disc of each slice two radii thick, the same discs all phase long. Slicing
// afresh at every measurement would let a disc that crosses a slice boundary by a nanometre change a slice's
// width by a diameter.
struct StrainReference {
  double width = 0, height = 0;
  bool valid = false;
  std::vector<uint32_t> left, right, bottom, top;  // the followed discs, pairwise (left[k] with right[k])
  // The interior discs (centres more than interior_margin inside the specimen's rectangle at the reference)
  // and their centres then: the interior strain is the affine fit of their displacements since.
  std::vector<uint32_t> interior;
  std::vector<Vec2> interior_pos;
  // The area the interior discs stand for at the reference: their discs' area over the solid fraction of the
  // interior rectangle (discs clipped to it), so that a Love–Weber sum over those discs alone is a stress.
  double interior_area = 0;
  static StrainReference of(const Scene& s);
};

// The margin of the interior: on each side, the larger of 15 % of the specimen's extent that way (width for
// the sides, height for the platens) and 3 mean disc diameters.
inline constexpr double interior_margin_fraction = 0.15, interior_margin_diameters = 3;
inline constexpr size_t interior_min_discs = 10;  // fewer: the interior strain is not measured

// The rectangle `lo + margin … hi − margin`, margins as above, and the discs whose centres lie inside it.
Bounds interior_rectangle(const Particles& p, const Vec2& lo, const Vec2& hi);
std::vector<uint32_t> interior_discs(const Particles& p, const Vec2& lo, const Vec2& hi);

// The area of a disc (centre c, radius r) inside the rectangle lo…hi.
double disc_area_in_rectangle(const Vec2& c, double r, const Vec2& lo, const Vec2& hi);

// Least-squares affine displacement field u = G·X + c through displacements u_k = x_k − X_k: G is the
// displacement gradient, its symmetric part the small strain (extension positive). Needs three points not in
// a line; `valid` is false otherwise.
struct AffineFit {
  double gxx = 0, gxy = 0, gyx = 0, gyy = 0;  // G (∂u_x/∂X, ∂u_x/∂Y, ∂u_y/∂X, ∂u_y/∂Y)
  double cx = 0, cy = 0;
  bool valid = false;
};
AffineFit fit_affine(const std::vector<Vec2>& reference, const std::vector<Vec2>& current);

struct Measures {
  bool box = false;
  double width = 0, height = 0;
  double axial_strain = 0, lateral_strain = 0, volumetric_strain = 0;  // compression positive
  double stress_left = 0, stress_right = 0, stress_bottom = 0, stress_top = 0;  // compression positive, Pa
  double axial_stress = 0, lateral_stress = 0, deviator = 0;
  // The load whose peak a stop rule watches and a report calls the strength: the deviator in compression,
  // the tensile stress (positive) in direct tension.
  double load = 0;
  double sxx = 0, syy = 0, sxy = 0;  // average stress tensor from contacts, compression positive
  size_t contacts = 0, wall_contacts = 0;
  double coordination = 0;
  double kinetic_energy = 0, strain_energy = 0;
  double unbalanced_ratio = 0;
  size_t bonds_intact = 0, bonds_broken = 0;
  double released_energy = 0;  // strain energy set free by bond breaks so far (J)
  double max_overlap_ratio = 0;  // largest contact overlap over the smaller radius
  // From the affine fit to the interior discs (compression positive; NaN where not measured: only at record
  // steps, with a reference of at least interior_min_discs interior discs).
  double interior_axial_strain = std::nan(""), interior_lateral_strain = std::nan(""), interior_shear_strain = std::nan("");
  // The Love–Weber stress of the same interior discs' contacts over the area they stand for (compression
  // positive; axial y, lateral x): measured where a simulation's contacts are at hand.
  double interior_axial_stress = std::nan(""), interior_lateral_stress = std::nan("");
  size_t interior_count = 0;
};

// Width and height of the specimen: between the walls where there are walls (side walls, platens),
// otherwise the particles' extent (an unconfined specimen between platens has no side walls).
struct Extent {
  double width = 0, height = 0;
};
Extent specimen_extent(const Scene& s);

// The specimen's rectangle: between the walls where all four exist, else the discs' extent.
Bounds specimen_bounds(const Scene& s);

// Length of specimen boundary a wall supports: the specimen's extent along it.
double support_length(const Scene& s, int wall, const Extent& e);
double support_length(const Scene& s, int wall);

// Stress a wall carries, compression positive: −F·inward / (supported length · thickness). Pass the extent
// when several walls are measured at once: without side walls it costs a pass over the particles.
double wall_stress(const Scene& s, int wall, const Extent& e);
double wall_stress(const Scene& s, int wall);

Measures measure(const Simulation& sim, const StrainReference& ref);
// Adds the interior strain to `m` (a pass over the interior discs): phases call it at record steps only.
void measure_interior(const Scene& s, const StrainReference& ref, Measures& m);
// The interior strain and the interior stress (a pass over the contacts as well).
void measure_interior(const Simulation& sim, const StrainReference& ref, Measures& m);
// The same, completed by the controllers that act as boundaries without walls (grips, membranes).
Measures measure(const Simulation& sim, const StrainReference& ref, const std::vector<Controller*>& controllers);

}  // namespace rockdem
