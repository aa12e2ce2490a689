# A small bonded uniaxial test for the tradeoff tests: 20 × 30 discs, jiang_bond with strength scatter.
name: small_uniaxial
seed: 1
thickness: 1 m
material: {density: 2650 kg/m^3}
contact_law: {name: jiang_bond, modulus: 60 GPa, stiffness_ratio: 2.5, tensile_strength: 20 MPa, compressive_strength: 400 MPa,
              shear_strength: 30 MPa, rolling_factor: 0.33, strength_scatter: normal, scatter_cv: 0.2}
specimen: {packer: hex_lattice, columns: 20, rows: 30, radius: 0.5 mm}
recorders:
  - {kind: report, phase: load, every: 20}
phases:
  - name: bond
    modifiers: [{kind: bond_installer, gap: 1.0e-9 m}, {kind: remove_walls, walls: [left, right]}]
    stop: {steps: 10}
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.1 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.02}
