# The Lac du Bonnet suite on the two-disc clump specimen (specimen_clumps.yaml) with laws/jiang_bond_clumps.yaml:
# uniaxial, biaxial at 5, 10 and 20 MPa, direct tension, and the Brazilian disc of specimen_disc_circle_clumps.yaml
# in the ISRM jaws. (The sweep kept in measured/clumps/suite_sweep/ ran before the Brazilian test was added; its
# figures for it are measured/clumps/brazilian.csv.)
#   rockdem run scenarios/ldb/suite_clumps.yaml        rockdem sweep scenarios/ldb/suite_clumps_sweep.yaml
suite: ldb_suite_clumps
description: Lac du Bonnet granite on rigid two-disc clumps — uniaxial, biaxial at 5, 10 and 20 MPa, direct tension, Brazilian.
law: jiang_bond_clumps
targets: lac_du_bonnet.yaml
tests:
  - {name: uniaxial, scenario: uniaxial.yaml, set: [specimen.scenario=specimen_clumps.yaml]}
  - {name: biaxial_5MPa, scenario: biaxial.yaml, vars: {confining: 5 MPa}, set: [specimen.scenario=specimen_clumps.yaml]}
  - {name: biaxial_10MPa, scenario: biaxial.yaml, vars: {confining: 10 MPa}, set: [specimen.scenario=specimen_clumps.yaml]}
  - {name: biaxial_20MPa, scenario: biaxial.yaml, vars: {confining: 20 MPa}, set: [specimen.scenario=specimen_clumps.yaml]}
  - {name: direct_tension, scenario: tension.yaml, set: [specimen.scenario=specimen_clumps.yaml]}
  - {name: brazilian, scenario: brazilian_circle_jaws.yaml, set: [specimen.scenario=specimen_disc_circle_clumps.yaml]}
