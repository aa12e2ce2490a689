# expect: contact_law.shear_strength: missing required key
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: parallel_bond
  kn: 1e8
  bond_modulus: 50 GPa
  tensile_strength: 10 MPa
specimen:
  packer: hex_lattice
  columns: 4
  rows: 4
  radius: 1 mm
recorders:
  - kind: series
    every: 100
phases:
  - name: load
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
