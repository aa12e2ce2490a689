# expect: phases[1].controllers[0].bottom: the two bands must be different groups
seed: 1
contact_law: {name: jiang_bond, modulus: 10 GPa, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: bond
    modifiers: [{kind: group, name: band}]
    stop: {steps: 1}
  - name: pull
    controllers: [{kind: grip, top: band, bottom: band, velocity: 0.01 m/s}]
    stop: {steps: 10}
