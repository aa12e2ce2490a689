# The main job on a specimen with discs half the size (about 3,300 discs instead of 830): the same
# uniaxial.yaml, run as a one-test suite with finer vars. Slower (about eight times: four times the discs, half
# the time step); the resolution study in scenarios/ldb/README.md compares the two.
suite: ldb_uniaxial_large
law: jiang_bond
targets: lac_du_bonnet.yaml
tests:
  - {name: uniaxial, scenario: uniaxial.yaml, vars: {r_min: 0.3 mm, r_max: 0.498 mm}}
