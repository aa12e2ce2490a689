# expect: group 'core' is never filled
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 10 MPa, shear_strength: 2 MPa}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases:
  - name: bond
    modifiers: [{kind: bond_installer, groups: [core]}]
    stop: {steps: 1}
