# expect: name: a second flaw named f; give each flaw its own name
seed: 1
contact_law: {name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: cut
    modifiers: [{kind: flaw, name: f, length: 2 mm, aperture: 1 mm}, {kind: flaw, name: f, length: 2 mm, aperture: 1 mm, offset_y: 3 mm}]
    stop: {steps: 1}
