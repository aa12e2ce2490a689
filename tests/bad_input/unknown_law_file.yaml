# expect: law: no law file
law: no_such_law
seed: 1
contact_law: {name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - {name: load, stop: {steps: 10}}
