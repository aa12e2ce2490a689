# The parallel bond on the same suite, specimens, seeds, figures and constraints as
# calibrate_jiang_admissible.yaml, so the two laws' results compare side by side. Free: the bond strengths and
# moduli; the shipped set (laws/parallel_bond.yaml) is the start.
#   rockdem calibrate scenarios/ldb/calibrate_parallel_bond.yaml --jobs 2
#   rockdem calibrate scenarios/ldb/calibrate_parallel_bond.yaml --jobs 2 --max-evals 1   (the shipped set, five seeds)
calibrate: ldb_calibrate_parallel_bond
description: parallel_bond against the Lac du Bonnet suite
suite: suite.yaml
seeds: 5
set: [law=parallel_bond]
free:
  - {key: contact_law.tensile_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 235 MPa}
  - {key: contact_law.shear_strength, lo: 50 MPa, hi: 500 MPa, log: true, start: 157 MPa}
  - {key: contact_law.modulus, lo: 30 GPa, hi: 200 GPa, log: true, start: 92 GPa}
  - {key: contact_law.bond_modulus, lo: 20 GPa, hi: 200 GPa, log: true, start: 62 GPa}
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
