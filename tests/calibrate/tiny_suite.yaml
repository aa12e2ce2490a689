# The calibration tests' suite: one small bonded uniaxial test (12 × 20 discs), fast enough to run for two
# seeds at several points in a few seconds.
suite: tiny_suite
law: tiny_bond
targets: tiny_targets.yaml
tests:
  - {name: uniaxial, scenario: tiny_uniaxial.yaml}
