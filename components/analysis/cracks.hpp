#pragma once
// Cracks and fragments as graphs (Boost.Graph): broken bonds are micro-cracks; micro-cracks that share a disc,
// or lie within a stated distance, form macro-cracks (the connected components); flaws joined through a crack
// have coalesced. Fragments are the connected components of the intact-bond graph. Pure functions of the
// break log and the flaw geometry, tested on constructed sets; the rules and the angles they use are written
// out in components/analysis/CRACKS.md.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "framework/break_modes.hpp"
#include "framework/flaw.hpp"
#include "framework/vec.hpp"

namespace rockdem::analysis {

// One broken bond, as the break log holds it, with the axial stress of the specimen when it broke.
struct MicroCrack {
  uint64_t step = 0;
  double stress = 0;  // Pa, compression positive
  uint32_t i = 0, j = 0;
  Vec2 point = Vec2::Zero(), normal = Vec2::Zero();
  BreakMode mode = BreakMode::none;
  double size = 0;  // its length along the crack (m): the bond's width
  double normal_force = 0;  // N, compression positive, when it broke
};

// Tensile (opening) micro-cracks: `tension`; `rolling` (a bending failure opens the bond from one edge); and
// `shear` or `combined` under a net tensile normal force (the bond opens as it fails: a mixed-mode opening,
// which the Jiang envelope logs as shear near −R_t). Shear micro-cracks: the rest, and `compression`.
bool is_tensile(const MicroCrack& m);

struct CrackOptions {
  double link_distance = 0;    // micro-cracks whose points are closer than this also link (m); a shared disc always does
  size_t min_size = 5;         // micro-cracks a component needs to be a macro-crack (smaller ones are counted, not classified)
  double tip_radius = 0;       // an initiation point this close to a tip started "at the tip" (m)
  double touch_distance = 0;   // a micro-crack this close to a flaw's outline touches the flaw (m)
  size_t initiation_count = 3; // the centroid of a crack's first k micro-cracks is where it started
  double tensile_above = 0.7;  // a crack with this share of tensile breaks or more is tensile
  double shear_above = 0.7;    // this share of shear breaks or more is shear; otherwise mixed
  Vec2 loading_axis = Vec2(0, 1);  // direction of σ1
};

struct Crack {
  int id = 0;                     // 1, 2, … in the order the cracks started
  std::vector<size_t> members;    // indices into the micro-crack list, in time order
  uint64_t start_step = 0;
  double start_stress = 0;        // stress of its first micro-crack
  Vec2 start_point = Vec2::Zero();  // centroid of its first initiation_count micro-cracks
  std::vector<Vec2> path;         // polyline along its principal axis
  double length = 0;              // of the path (m)
  double orientation = 0;         // principal axis, degrees from +x in [0, 180)
  double angle_to_loading = 0;    // acute angle between the principal axis and σ1, degrees
  double tensile_share = 0, shear_share = 0;
  std::string mode;               // "tensile", "shear", "tensile-shear" or "shear-tensile" (mixed: which came first)
  std::string origin;             // "tip", "face" or "far-field"
  int origin_flaw = -1;           // index of the flaw it started at (-1: far-field)
  int origin_tip = -1;            // 0 or 1 for "tip"
  std::vector<int> flaws_touched; // indices of the flaws it touches
  std::string type;               // "wing", "anti-wing", "coplanar secondary", "oblique secondary",
                                  // "face tensile", "face shear", "face mixed", "far-field tensile", …
};

struct Coalescence {
  int flaw_a = 0, flaw_b = 0;  // flaw indices, a < b
  uint64_t step = 0;
  double stress = 0;
  int crack = 0;               // id of the macro-crack that joins them (at the end of the run)
  std::string mode;            // "tensile", "shear" or "mixed": the breaks of the joining set at that step
  std::string geometry;        // "tip-tip", "tip-face", "face-face": where the joining set touches each flaw
  std::string category() const { return mode + ", " + geometry; }
};

struct CrackReport {
  std::vector<Crack> cracks;            // macro-cracks only (at least min_size micro-cracks), by id
  std::vector<int> crack_of;            // per micro-crack: id of its macro-crack, 0 for none
  size_t clusters = 0;                  // components below min_size
  std::vector<Coalescence> coalescences;  // in the order they happened
};

// The options of a specimen whose mean disc diameter is d̄, every distance given in disc diameters (CRACKS.md, "In
// a run"): the report recorder's, so that a crack is named alike at any resolution (tests/unit/test_cracks_resolution.cpp).
inline CrackOptions crack_options_in_diameters(double mean_diameter, double link_diameters, double tip_radius_diameters,
                                               double touch_diameters, size_t min_size) {
  CrackOptions o;
  o.link_distance = link_diameters * mean_diameter;
  o.tip_radius = tip_radius_diameters * mean_diameter;
  o.touch_distance = touch_diameters * mean_diameter;
  o.min_size = min_size;
  return o;
}

// `micro` must be in time order (as the break log is).
CrackReport analyse_cracks(const std::vector<MicroCrack>& micro, const std::vector<Flaw>& flaws, const CrackOptions& o);

struct Fragment {
  size_t discs = 0;
  double area = 0;  // m²
};

// Connected components of the graph of `n` discs joined by `intact_bonds`, largest area first.
std::vector<Fragment> fragments(size_t n, const std::vector<std::pair<uint32_t, uint32_t>>& intact_bonds,
                                const std::vector<double>& area);

}  // namespace rockdem::analysis
