# expect: a flaw's name is letters, digits, _ and - only
seed: 1
contact_law: {name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: cut
    modifiers: [{kind: flaw, name: "a,b", length: 2 mm, aperture: 1 mm}]
    stop: {steps: 1}
