# Calibration of jiang_bond on rigid two-disc clumps (suite_clumps.yaml, laws/jiang_bond_clumps.yaml) to Lac du
# Bonnet granite, over five seeds, with the constraints of calibrate_jiang_admissible.yaml so that the disc and
# clump routes are compared by one rule. The free keys are the strip's tensile strength σ_t, the cement's
# modulus E_b = kn/t, kn/ks and the share of touching pairs left unbonded (pre-existing micro-cracks), each
# inside the range where it keeps its physical meaning; every other key stays at its bound (rolling_factor 1,
# R_r = M_p; rolling_residual 3, the broken strip's width as a flat contact). Points whose set breaks a
# physical bound are refused by the runs and count as infeasible. The start is laws/jiang_bond_clumps.yaml.
# Ten points, 2026-12-18 (scenarios/ldb/measured/calibrate_jiang_clumps/): the best, objective 33.1, gives up UCS
# for the tensile strengths (UCS 99 MPa); no point reaches the granite's UCS with its tensile strengths.
#   rockdem calibrate scenarios/ldb/calibrate_jiang_clumps.yaml --jobs 2
calibrate: ldb_calibrate_jiang_clumps
description: jiang_bond on two-disc clumps against the Lac du Bonnet suite
suite: suite_clumps.yaml
seeds: 5
set: [law=jiang_bond_clumps]
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 300 MPa, log: true, start: 215.1 MPa}
  - {key: contact_law.unbonded_fraction, lo: 0.0, hi: 0.45, start: 0.3}
  - {key: contact_law.modulus, lo: 40 GPa, hi: 160 GPa, log: true, start: 79 GPa}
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
max_evals: 10
tolerance: 1.0e-3
