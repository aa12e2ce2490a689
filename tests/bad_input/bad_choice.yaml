# expect: material.mass_model: 'cube' is not allowed, expected one of: disc, sphere
name: bad
seed: 1
material:
  density: 2650 kg/m^3
  mass_model: cube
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
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
