# The Brazilian disc of specimen_disc_circle.yaml (packed inside a rigid circle of arcs) with grain shape: every
# disc replaced by a rigid clump of two overlapping discs of its area, grown in place with the arcs still, then
# every clump scaled by one factor until the mean stress inside the circle is the installation stress at rest
# (as the disc specimen's genesis holds it: a circle cannot hold a stress by moving its arcs).
name: ldb_specimen_disc_circle_clumps
seed: $packing_seed
material: {density: 2630 kg/m^3}
vars:
  packing_seed: 7         # the packing's draws, its discs' and the clumps' turns; the tests pass their own, 7 by default
  r_min: 0.6 mm
  r_max: 0.996 mm
  installation_stress: 0.1 MPa
  bond_gap: 0.01 mm
  members: 2
  aspect_ratio: 1.5
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen: {packer: load, scenario: specimen_disc_circle.yaml, vars: {r_min: $r_min, r_max: $r_max, packing_seed: $packing_seed}}
recorders:
  - {kind: series, every: 1000}
  - {kind: specimen_report, gap: $bond_gap}
phases:
  - name: clump
    modifiers: [{kind: clumps, members: $members, aspect_ratio: $aspect_ratio, stress: $installation_stress, growth_steps: 80000}]
    stop: {equilibrium: 1.0e-4, max_steps: 200000}
    zero_velocities: true
    save_specimen: specimen.h5
