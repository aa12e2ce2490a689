# The Lac du Bonnet specimen, built once and shared by every test and every law (the tests load it with
# `packer: load, scenario: specimen.yaml`). Potyondy & Cundall's (2004) material genesis, with a plain
# frictional contact so that the specimen does not depend on the bond law under test (each test then bonds it
# with its own law):
#   1. a compact initial assembly: radius expansion to porosity 0.16 against servo walls at 1 MPa;
#   2. the installation stress, low against the rock's strength (they use 0.1 MPa), held by the four walls
#      until the assembly is at rest; specimen.json reports the stress locked in;
#   3. floater elimination: discs with fewer than 3 contacts are moved and enlarged until they have 3;
#   4. bonding, by each test's bond_installer.
# A contact, for the floaters and the report, is what the tests' bond installer bonds: a gap below 0.01 mm
# (keep `bond_gap` equal to the installers' gap). Size as in Potyondy & Cundall (2004): 31.7 × 63.4 mm, radii
# uniform in [r_min, 1.66 r_min]. r_min 0.6 mm gives about 830 discs.
name: ldb_specimen
seed: $packing_seed
material: {density: 2630 kg/m^3}
vars:
  packing_seed: 7         # the packing's draws (radii, places); the tests pass their own packing_seed, 7 by default
  r_min: 0.6 mm
  r_max: 0.996 mm
  installation_stress: 0.1 MPa
  bond_gap: 0.01 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: radius_expansion
  width: 31.7 mm
  height: 63.4 mm
  r_min: $r_min
  r_max: $r_max
  porosity: 0.16
  stress: 1 MPa           # compacts the initial assembly; the installation stress follows
recorders:
  - {kind: series, every: 1000}
  - {kind: specimen_report, gap: $bond_gap}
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
    save_specimen: specimen.h5
