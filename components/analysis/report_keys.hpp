#pragma once
// The keys of report.json, written by the report recorder and read by suites and comparisons: one place, so a
// renamed figure cannot leave a reader looking for the old name. Values are SI.
namespace rockdem::report_keys {

// Every report.
inline constexpr const char* test = "test";  // "compression", "direct_tension" or "brazilian"
inline constexpr const char* law = "law";
inline constexpr const char* specimen_hash = "specimen_hash";
inline constexpr const char* particles = "particles";
inline constexpr const char* phase = "phase";
inline constexpr const char* admissible = "admissible";                  // the set keeps its physical bounds
inline constexpr const char* inadmissible_bounds = "inadmissible_bounds";  // "key: bound" for each one it breaks
inline constexpr const char* error = "error";  // the curve could not be analysed
inline constexpr const char* bonds_broken = "bonds_broken";  // {mode: count}
inline constexpr const char* kinetic_to_strain_energy_at_peak = "kinetic_to_strain_energy_at_peak";
inline constexpr const char* inertial_number_at_peak = "inertial_number_at_peak";

// Compression (and E, ν in tension).
inline constexpr const char* confining_stress = "confining_stress";
inline constexpr const char* young_modulus = "young_modulus";
inline constexpr const char* poisson_ratio = "poisson_ratio";
inline constexpr const char* elastic_rule = "elastic_rule";
inline constexpr const char* peak_stress = "peak_stress";
inline constexpr const char* ucs = "ucs";  // only when unconfined
inline constexpr const char* peak_strain = "peak_strain";
inline constexpr const char* platen_stress_ratio_at_peak = "platen_stress_ratio_at_peak";
inline constexpr const char* sigma_cc = "sigma_cc";
inline constexpr const char* sigma_ci = "sigma_ci";
inline constexpr const char* sigma_ci_source = "sigma_ci_source";
inline constexpr const char* sigma_ci_strain = "sigma_ci_strain";
inline constexpr const char* sigma_ci_bond_breakage = "sigma_ci_bond_breakage";
inline constexpr const char* sigma_cd = "sigma_cd";
inline constexpr const char* stages = "stages";
// Interior strain (affine fit to the discs away from the boundaries), the same window as E and ν.
inline constexpr const char* young_modulus_interior = "young_modulus_interior";
inline constexpr const char* poisson_ratio_interior = "poisson_ratio_interior";
inline constexpr const char* interior_discs = "interior_discs";
// ISRM moduli (pre-peak): at 50 % of the peak, and the initial tangent (5–20 % of the peak).
inline constexpr const char* tangent_modulus_at_half_peak = "tangent_modulus_at_half_peak";
inline constexpr const char* secant_modulus_at_half_peak = "secant_modulus_at_half_peak";
inline constexpr const char* poisson_ratio_tangent_at_half_peak = "poisson_ratio_tangent_at_half_peak";
inline constexpr const char* initial_tangent_modulus = "initial_tangent_modulus";
inline constexpr const char* axial_strain_at_peak = "axial_strain_at_peak";
inline constexpr const char* lateral_strain_at_peak = "lateral_strain_at_peak";
inline constexpr const char* broken_bond_fraction_at_half_peak = "broken_bond_fraction_at_half_peak";
inline constexpr const char* bonds_at_start = "bonds_at_start";
inline constexpr const char* flags = "flags";  // array of strings: "second_peak", "zero_width_stage"
inline constexpr const char* second_peak_dip_stress = "second_peak_dip_stress";  // where the tangent first dipped

// Cracks (every test): macro-cracks from the bond breaks, the flaws and their coalescence, the fragments.
inline constexpr const char* flaws = "flaws";            // [{name, closed, centre_x, centre_y, length, aperture, angle_deg}]
inline constexpr const char* flaw_pairs = "flaw_pairs";  // [{flaws, ligament, bridging_angle_deg, overlap, spacing}]
inline constexpr const char* macro_cracks = "macro_cracks";
inline constexpr const char* micro_crack_clusters = "micro_crack_clusters";
inline constexpr const char* crack_types = "crack_types";  // {type: count}
inline constexpr const char* first_crack_stress = "first_crack_stress";  // at a flaw, when there are flaws
inline constexpr const char* first_crack_type = "first_crack_type";
inline constexpr const char* first_crack_id = "first_crack_id";
inline constexpr const char* coalescence_stress = "coalescence_stress";  // two flaws or more; null: none
inline constexpr const char* coalescence_category = "coalescence_category";
inline constexpr const char* fragments = "fragments";
inline constexpr const char* largest_fragment_share = "largest_fragment_share";  // of the specimen's disc area

// Tension and Brazilian.
inline constexpr const char* tensile_strength = "tensile_strength";
inline constexpr const char* peak_load = "peak_load";
inline constexpr const char* diameter = "diameter";
inline constexpr const char* central_breaks = "central_breaks";
inline constexpr const char* split_through_centre = "split_through_centre";
inline constexpr const char* platen_contacts_at_peak = "platen_contacts_at_peak";      // a platen's, the two's mean
inline constexpr const char* platen_contact_arc_at_peak = "platen_contact_arc_at_peak";  // rad, the two's mean
inline constexpr const char* platen_contact_offset_at_peak = "platen_contact_offset_at_peak";  // rad, off the axis

// A suite's report.json adds these (from the whole suite).
inline constexpr const char* suite = "suite";
inline constexpr const char* direct_tensile_strength = "direct_tensile_strength";
inline constexpr const char* friction_angle = "friction_angle";  // degrees
inline constexpr const char* cohesion = "cohesion";
inline constexpr const char* ucs_to_tensile_ratio = "ucs_to_tensile_ratio";

}  // namespace rockdem::report_keys
