# Calibration of the admissible jiang_bond (laws/jiang_bond_admissible.yaml) to Lac du Bonnet granite, over five
# seeds, with the constraints of a sound bonded specimen. The free keys are the bond's tensile strength, its
# stiffness, kn/ks, and the share of touching pairs left unbonded at installation (interlocking option (c) of
# scenarios/ldb/README.md, What the calibration reaches); rolling_factor stays at its physical bound, 1 (R_r = M_p), where the first trials put it.
# Points whose set breaks a physical bound are refused by the runs and count as infeasible. The start is the
# best point of the first search (σ_t 130 → 215 MPa, kn/ks 1.5 → 2), which ran with the suite's earlier
# Brazilian test (the carved disc); this search is against the suite's Brazilian test now.
#   rockdem calibrate scenarios/ldb/calibrate_jiang_admissible.yaml --jobs 2
calibrate: ldb_calibrate_jiang_admissible
description: admissible jiang_bond against the Lac du Bonnet suite
suite: suite.yaml
seeds: 5
set: [law=jiang_bond_admissible]
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 300 MPa, log: true, start: 215.1 MPa}
  - {key: contact_law.unbonded_fraction, lo: 0.0, hi: 0.45, start: 0.3}
  - {key: contact_law.modulus, lo: 60 GPa, hi: 250 GPa, log: true, start: 140 GPa}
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
max_evals: 18
tolerance: 1.0e-3
