# expect: group_contact_law[0]: give one of groups, flaws or within
name: bad
seed: 1
contact_law: {name: jiang_bond, kn: 1.0e7, tensile_strength: 1 MPa, compressive_strength: 40 MPa, shear_strength: 1 MPa}
group_contact_law: [{within: grain, groups: [grain_0], tensile_strength: 2 MPa}]
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases:
  - name: bond
    modifiers: [{kind: voronoi_grains, grain_size: 4 mm}, {kind: bond_installer}]
    stop: {steps: 10}
