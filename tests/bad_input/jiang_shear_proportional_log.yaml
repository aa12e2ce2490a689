# expect: contact_law.rolling_factor: not physically admissible: R_r = ρ_r·B·R_s exceeds the strip's fully plastic moment
name: bad
seed: 1
material:
  density: 2650 kg/m^3
contact_law:
  name: jiang_bond
  kn: 1e8
  tensile_strength: 10 MPa
  compressive_strength: 400 MPa
  shear_strength: 2 MPa
  rolling_strength: shear_proportional
  rolling_factor: 3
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
