# One point beside the rigid-grain calibration (calibrate_jiang_rigid_grains.yaml), evaluated with the same
# objective and constraints: the strip's tensile strength near the top of the searched range (290 of 300 MPa),
# the unbonded share at the start's 0.30, kn/ks at 2.5 (which the calibration's points show brings ν into its
# band). The calibration's start put UCS/DT at 27 (the granite's 29) with the Brazilian strength 2.5 × the lab's;
# this point asks whether the UCS and the direct tension reach their bands together when σ_t is raised.
# Measured: scenarios/ldb/measured/calibrate_jiang_rigid_grains/point/.
#   rockdem calibrate scenarios/ldb/calibrate_jiang_rigid_grains_point.yaml --jobs 2
calibrate: ldb_calibrate_jiang_rigid_grains_point
description: one point of jiang_bond on rigid 2.5 mm grains near the tensile-strength bound, against the Lac du Bonnet suite
suite: suite_rigid_grains.yaml
seeds: 5
set: [law=jiang_bond_rigid_grains]
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 300 MPa, log: true, start: 290 MPa}
  - {key: contact_law.unbonded_fraction, lo: 0.0, hi: 0.45, start: 0.3}
  - {key: contact_law.modulus, lo: 30 GPa, hi: 160 GPa, log: true, start: 65 GPa}
  - {key: contact_law.stiffness_ratio, lo: 1.0, hi: 3.0, start: 2.5}
figures:
  - {figure: ucs, weight: 1}
  - {figure: young_modulus, weight: 1}
  - {figure: poisson_ratio, weight: 1}
  - {figure: brazilian_strength, weight: 1}
  - {figure: direct_tensile_strength, weight: 1}
  - {figure: friction_angle, weight: 1}
constraints:
  - {figure: sigma_cd/ucs, min: 0.7}
  - {figure: tangent_modulus_at_half_peak/initial_tangent_modulus, min: 0.85}
  - {figure: broken_bond_fraction_at_half_peak, max: 0.02}
  - {figure: admissible, equals: true}
algorithm: cobyla
max_evals: 1
tolerance: 1.0e-3
