# expect: specimen.file: no such specimen file
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: linear
  modulus: 100 MPa
  friction: 0.5
specimen:
  packer: load
  file: nowhere/specimen.h5
recorders:
  - kind: series
    every: 100
phases:
  - name: load
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
