# The Brazilian disc: a square of the same discs as specimen.yaml, made by the same genesis (compact assembly,
# installation stress, floater elimination), then cut to the inscribed disc (D = 31.7 mm); the top and bottom
# walls stay as the platens, just touching the poles.
name: ldb_specimen_disc
seed: $packing_seed
material: {density: 2630 kg/m^3}
vars:
  packing_seed: 7         # the packing's draws; the tests pass their own packing_seed, 7 by default
  r_min: 0.6 mm
  r_max: 0.996 mm
  installation_stress: 0.1 MPa
  bond_gap: 0.01 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: radius_expansion
  width: 31.7 mm
  height: 31.7 mm
  r_min: $r_min
  r_max: $r_max
  porosity: 0.16
  stress: 1 MPa
recorders: [{kind: series, every: 1000}]
phases:
  - name: install
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $installation_stress}]
    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}
    zero_velocities: true
  - name: floaters
    modifiers: [{kind: floaters, min_contacts: 3, gap: $bond_gap, stress: $installation_stress}]
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: $installation_stress}]
    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}
    zero_velocities: true
  - name: carve
    modifiers:
      - {kind: carve}
      - {kind: remove_walls, walls: [left, right]}
    stop: {steps: 1}
    zero_velocities: true
    save_specimen: specimen.h5
