# The calibration tests' file: one free key of the tiny suite, two seeds, four points.
calibrate: tiny_calibration
suite: tiny_suite.yaml
seeds: 2
free:
  - {key: contact_law.tensile_strength, lo: 10 MPa, hi: 40 MPa}
figures:
  - {figure: ucs, weight: 1}
constraints:
  - {figure: sigma_cd/ucs, min: 0.7}
  - {figure: tangent_modulus_at_half_peak/initial_tangent_modulus, min: 0.85}
  - {figure: broken_bond_fraction_at_half_peak, max: 0.02}
  - {figure: admissible, equals: true}
algorithm: cobyla
max_evals: 4
