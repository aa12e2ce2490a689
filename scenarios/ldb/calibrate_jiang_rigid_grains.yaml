# Calibration of jiang_bond on the rigid-grain model (suite_rigid_grains.yaml: rigid 2.5 mm Voronoi grains of the
# disc specimen, bonds on grain boundaries only; laws/jiang_bond_rigid_grains.yaml) to Lac du Bonnet granite, over
# five seeds, with the free keys, ranges, figures and constraints of calibrate_jiang_clumps.yaml, so that discs,
# clumps and rigid grains are compared by one rule (the modulus range reaches down to 30 GPa: rigid grains
# stiffen the specimen more than two-disc clumps). The residual friction stays at the start's 0.5 (at 1.0 these
# grains jam). Points whose set breaks a physical bound are refused by the runs and count as infeasible.
#   rockdem calibrate scenarios/ldb/calibrate_jiang_rigid_grains.yaml --jobs 2
calibrate: ldb_calibrate_jiang_rigid_grains
description: jiang_bond on rigid 2.5 mm grains against the Lac du Bonnet suite
suite: suite_rigid_grains.yaml
seeds: 5
set: [law=jiang_bond_rigid_grains]
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 300 MPa, log: true, start: 215.1 MPa}
  - {key: contact_law.unbonded_fraction, lo: 0.0, hi: 0.45, start: 0.3}
  - {key: contact_law.modulus, lo: 30 GPa, hi: 160 GPa, log: true, start: 65 GPa}
  - {key: contact_law.stiffness_ratio, lo: 1.0, hi: 3.0, start: 2.0}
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
