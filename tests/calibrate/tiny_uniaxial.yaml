# A small bonded uniaxial test for the calibration tests: 12 × 20 discs, jiang_bond with strength scatter
# (the seed draws the scatter).
name: tiny_uniaxial
law: tiny_bond
seed: 1
thickness: 1 m
material: {density: 2650 kg/m^3}
specimen: {packer: hex_lattice, columns: 12, rows: 20, radius: 0.5 mm}
recorders:
  - {kind: report, phase: load, every: 20}
phases:
  - name: bond
    modifiers: [{kind: bond_installer, gap: 1.0e-9 m}, {kind: remove_walls, walls: [left, right]}]
    stop: {steps: 10}
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.1 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.02}
