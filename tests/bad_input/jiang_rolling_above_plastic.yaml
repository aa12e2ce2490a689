# expect: contact_law.rolling_factor: not physically admissible: rolling_factor 1.5 exceeds 1
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: jiang_bond
  kn: 1e8
  tensile_strength: 10 MPa
  compressive_strength: 400 MPa
  shear_strength: 5 MPa
  envelope: teardrop
  rolling_factor: 1.5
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
