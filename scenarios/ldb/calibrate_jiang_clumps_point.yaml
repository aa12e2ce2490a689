# One point beside the clump calibration (calibrate_jiang_clumps.yaml), evaluated with the same objective and
# constraints: the strip's tensile strength near the top of the searched range (295 of 300 MPa) and the unbonded
# share at 0.41, where the calibration's points put the strength ratio UCS/DT near the granite's 29. It asks how far
# the UCS goes when the ratio is there. Measured: scenarios/ldb/measured/calibrate_jiang_clumps/point/.
#   rockdem calibrate scenarios/ldb/calibrate_jiang_clumps_point.yaml --jobs 2 --max-evals 1
calibrate: ldb_calibrate_jiang_clumps_point
description: one point of jiang_bond on two-disc clumps near the tensile-strength bound, against the Lac du Bonnet suite
suite: suite_clumps.yaml
seeds: 5
set: [law=jiang_bond_clumps]
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 300 MPa, log: true, start: 295 MPa}
  - {key: contact_law.unbonded_fraction, lo: 0.0, hi: 0.45, start: 0.41}
  - {key: contact_law.modulus, lo: 40 GPa, hi: 160 GPa, log: true, start: 79 GPa}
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
