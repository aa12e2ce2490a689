# expect: specimen.r_max: r_max must not be smaller than r_min
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: linear
  modulus: 100 MPa
  friction: 0.5
specimen:
  packer: radius_expansion
  width: 10 mm
  height: 20 mm
  r_min: 0.5 mm
  r_max: 0.3 mm
  stress: 0.1 MPa
recorders:
  - kind: series
    every: 100
phases:
  - name: load
    controllers:
      - {kind: platen, walls: [top], velocity: 0.01 m/s}
    stop: {steps: 100}
