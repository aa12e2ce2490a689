# The Lac du Bonnet suite: every lab test of one law on one specimen, and one table beside the lab figures.
#   rockdem run scenarios/ldb/suite.yaml                        (jiang_bond)
#   rockdem run scenarios/ldb/suite.yaml --set law=parallel_bond
#   rockdem compare scenarios/ldb/suite.yaml --laws jiang_bond,parallel_bond
# The tests share the specimens of specimen.yaml and specimen_disc_circle.yaml, built once in the suite's folder.
# The Brazilian test loads a disc packed against its circle through the ISRM's curved jaws: a disc carved from
# the square specimen has a rim rough on the scale of a disc and is loaded off its axis (scenarios/ldb/README.md, the Brazilian
# test; until 2026-12-15 the suite used brazilian.yaml, the carved disc between flat platens).
# φ and c are fitted to the peaks of the uniaxial and the three biaxial tests.
suite: ldb_suite
description: Lac du Bonnet granite — uniaxial, biaxial at 5, 10 and 20 MPa, direct tension, Brazilian.
law: jiang_bond
targets: lac_du_bonnet.yaml
tests:
  - {name: uniaxial, scenario: uniaxial.yaml}
  - {name: biaxial_5MPa, scenario: biaxial.yaml, vars: {confining: 5 MPa}}
  - {name: biaxial_10MPa, scenario: biaxial.yaml, vars: {confining: 10 MPa}}
  - {name: biaxial_20MPa, scenario: biaxial.yaml, vars: {confining: 20 MPa}}
  - {name: direct_tension, scenario: tension.yaml}
  - {name: brazilian, scenario: brazilian_circle_jaws.yaml}
