# The Lac du Bonnet suite on the rigid-grain model: the disc specimens (specimen.yaml, and specimen_disc_circle.yaml
# for the Brazilian disc) with every Voronoi grain of 2.5 mm made one rigid clump of its discs (`voronoi_grains`
# with `rigid: true`, before the bond installer), so that bonds exist only on grain boundaries and nothing breaks
# inside a grain; laws/jiang_bond_rigid_grains.yaml. At 827 discs a 2.5 mm grain holds about two discs (402
# grains, 245 of them clumps, seed 1); at 3.5 mm and above, and with the same grains on the 3,308-disc packing,
# the grains jam in compression (scenarios/ldb/measured/rigid_grains/README.md).
#   rockdem run scenarios/ldb/suite_rigid_grains.yaml --jobs 2
suite: ldb_suite_rigid_grains
description: Lac du Bonnet granite on rigid 2.5 mm grains — uniaxial, biaxial at 5, 10 and 20 MPa, direct tension, Brazilian.
law: jiang_bond_rigid_grains
targets: lac_du_bonnet.yaml
tests:
  - {name: uniaxial, scenario: uniaxial.yaml, vars: {grain_size: 2.5 mm}, set: [phases.0.modifiers.0.rigid=true]}
  - {name: biaxial_5MPa, scenario: biaxial.yaml, vars: {confining: 5 MPa, grain_size: 2.5 mm}, set: [phases.0.modifiers.0.rigid=true]}
  - {name: biaxial_10MPa, scenario: biaxial.yaml, vars: {confining: 10 MPa, grain_size: 2.5 mm}, set: [phases.0.modifiers.0.rigid=true]}
  - {name: biaxial_20MPa, scenario: biaxial.yaml, vars: {confining: 20 MPa, grain_size: 2.5 mm}, set: [phases.0.modifiers.0.rigid=true]}
  - {name: direct_tension, scenario: tension.yaml, vars: {grain_size: 2.5 mm}, set: [phases.0.modifiers.0.rigid=true]}
  - {name: brazilian, scenario: brazilian_circle_jaws.yaml, vars: {grain_size: 2.5 mm}, set: [phases.0.modifiers.1.rigid=true]}
