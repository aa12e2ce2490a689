# The Lac du Bonnet specimen of specimen.yaml with grain shape: every disc replaced by a rigid clump of two
# overlapping discs of the same area (Cho, Martin & Sego 2007), turned at random, grown in place and brought to
# rest at the installation stress. Built once and shared like specimen.yaml; the tests load it with
# `packer: load, scenario: specimen_clumps.yaml`.
name: ldb_specimen_clumps
seed: $packing_seed
material: {density: 2630 kg/m^3}
vars:
  packing_seed: 7         # the packing's draws, its discs' and the clumps' turns; the tests pass their own, 7 by default
  r_min: 0.6 mm
  r_max: 0.996 mm
  compaction_stress: 1 MPa
  installation_stress: 0.1 MPa
  bond_gap: 0.01 mm
  members: 2
  aspect_ratio: 1.5
  discs_from: specimen.yaml   # the disc specimen whose discs become clumps (specimen_disc.yaml: the square one)
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen: {packer: load, scenario: $discs_from, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 1000}
  - {kind: specimen_report, gap: $bond_gap}
phases:
  # As the disc specimen was compacted at 1 MPa before its installation stress: the clumps grow against
  # servo walls at that stress and come to rest there, then the walls ease to the installation stress.
  - name: compact
    modifiers: [{kind: clumps, members: $members, aspect_ratio: $aspect_ratio, stress: $compaction_stress, growth_steps: 80000}]
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $compaction_stress}]
    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}
    zero_velocities: true
  - name: install
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $installation_stress}]
    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}
    zero_velocities: true
    save_specimen: specimen.h5
