# expect: contact_law.shear_strength: not physically admissible: R_s exceeds the strip's Coulomb shear capacity
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: jiang_bond
  kn: 1e8
  tensile_strength: 50 MPa
  compressive_strength: 2011 MPa
  shear_strength: 700 MPa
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
