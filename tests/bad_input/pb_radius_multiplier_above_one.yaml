# expect: contact_law.radius_multiplier: not physically admissible: radius_multiplier 1.5 exceeds 1
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: parallel_bond
  modulus: 60 GPa
  bond_modulus: 60 GPa
  tensile_strength: 100 MPa
  shear_strength: 100 MPa
  radius_multiplier: 1.5
specimen:
  packer: hex_lattice
  columns: 4
  rows: 4
  radius: 1 mm
phases:
  - name: load
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
