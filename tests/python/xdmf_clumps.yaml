# A small clump specimen for the xdmf test of clumps (tests/python/test_xdmf_clumps.py): about 275 discs packed
# by radius expansion, each replaced by a two-disc clump grown against servo walls, bonded with jiang_bond and
# loaded between platens for a few thousand steps.
name: xdmf_clumps
seed: 3
material: {density: 2630 kg/m^3}
contact_law: {name: jiang_bond, modulus: 60 GPa, stiffness_ratio: 2.5, tensile_strength: 20 MPa,
              compressive_strength: 400 MPa, shear_strength: 60 MPa, rolling_factor: 1.0, friction: 0.5}
specimen: {packer: radius_expansion, width: 15 mm, height: 30 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 1 MPa}
recorders:
  - {kind: series, every: 100}
  - {kind: xdmf, every: 500}
phases:
  - name: clump
    modifiers: [{kind: clumps, stress: 1 MPa, growth_steps: 4000}]
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, max_steps: 20000}
    zero_velocities: true
  - name: load
    modifiers: [{kind: bond_installer, gap: 0.05 mm}, {kind: remove_walls, walls: [left, right]}]
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.2 m/s}]
    stop: {steps: 3000}
