# The parallel bond on rigid two-disc clumps (suite_clumps.yaml, laws/parallel_bond_clumps.yaml) against Lac du
# Bonnet granite, by the rule of calibrate_parallel_bond.yaml (the same free keys and ranges, figures, constraints
# and seeds), so that discs and clumps compare for this law as calibrate_jiang_clumps.yaml compares them for
# jiang_bond. The start is laws/parallel_bond_clumps.yaml (the disc set with both moduli scaled by 69/122).
#   rockdem calibrate scenarios/ldb/calibrate_parallel_bond_clumps.yaml --jobs 2
# Measured 2026-12-23 (18 points, 45 min): best objective 62.5 at σ̄_t 52 MPa, UCS 107 ± 3 MPa, DT 11.0 ± 0.9 MPa,
# UCS/DT 9.8; scenarios/ldb/measured/calibrate_parallel_bond_clumps/ and measured/clumps/README.md.
calibrate: ldb_calibrate_parallel_bond_clumps
description: parallel_bond on two-disc clumps against the Lac du Bonnet suite
suite: suite_clumps.yaml
seeds: 5
set: [law=parallel_bond_clumps]
free:
  - {key: contact_law.tensile_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 235 MPa}
  - {key: contact_law.shear_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 157 MPa}
  - {key: contact_law.modulus, lo: 30 GPa, hi: 200 GPa, log: true, start: 52 GPa}
  - {key: contact_law.bond_modulus, lo: 20 GPa, hi: 200 GPa, log: true, start: 35 GPa}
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
max_evals: 18
tolerance: 1.0e-3
