# expect: kind: contact law 'linear' has no bonds
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: linear
  modulus: 100 MPa
  friction: 0.5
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
    modifiers: [{kind: bond_installer}]
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
