# expect: contact_law.envelope: 'parabolic' is not allowed, expected one of: log, thin, teardrop, mohr_coulomb, constant
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: jiang_bond
  kn: 1e8
  tensile_strength: 10 MPa
  compressive_strength: 100 MPa
  shear_strength: 20 MPa
  envelope: parabolic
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
