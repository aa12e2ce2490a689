# The parallel bond on rigid 2.5 mm grains (suite_rigid_grains.yaml, laws/parallel_bond_rigid_grains.yaml) against
# Lac du Bonnet granite, by the rule of calibrate_parallel_bond.yaml and calibrate_parallel_bond_clumps.yaml (the
# same free keys and ranges, figures, constraints and seeds), so that this law's routes compare as jiang_bond's do.
# The start is the clump calibration's best point.
#   rockdem calibrate scenarios/ldb/calibrate_parallel_bond_rigid_grains.yaml --jobs 2
# Measured 2026-12-23 (16 points, 8.7 min): best objective 40.0, UCS 148 ± 15 MPa, DT 6.9 ± 0.9 MPa, UCS/DT 21.5,
# φ 48.5°; scenarios/ldb/measured/calibrate_parallel_bond_rigid_grains/ and measured/rigid_grains/README.md.
calibrate: ldb_calibrate_parallel_bond_rigid_grains
description: parallel_bond on rigid 2.5 mm grains against the Lac du Bonnet suite
suite: suite_rigid_grains.yaml
seeds: 5
set: [law=parallel_bond_rigid_grains]
free:
  - {key: contact_law.tensile_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 52 MPa}
  - {key: contact_law.shear_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 156 MPa}
  - {key: contact_law.modulus, lo: 30 GPa, hi: 200 GPa, log: true, start: 42 GPa}
  - {key: contact_law.bond_modulus, lo: 20 GPa, hi: 200 GPa, log: true, start: 48 GPa}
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
max_evals: 16
tolerance: 1.0e-3
