# expect: phases[0].modifiers[0]: give both x and y of the centre, or neither
seed: 1
contact_law: {name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: cut
    modifiers: [{kind: carve, x: 3 mm}]
    stop: {steps: 1}
