# The Lac du Bonnet specimen, built once and shared by every test and every law (the tests load it with
# `packer: load, scenario: specimen.yaml`). Discs are packed by radius expansion and settled at a low
# isotropic stress with a plain frictional contact, so that the specimen does not depend on the bond law under
# test; each test then bonds it with its own law. Size as in Potyondy & Cundall (2004): 31.7 × 63.4 mm, radii
# uniform in [r_min, 1.66 r_min]. r_min 0.6 mm gives about 830 discs.
name: ldb_specimen
seed: 7
material: {density: 2630 kg/m^3}
vars:
  r_min: 0.6 mm
  r_max: 0.996 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: radius_expansion
  width: 31.7 mm
  height: 63.4 mm
  r_min: $r_min
  r_max: $r_max
  porosity: 0.16
  stress: 1 MPa           # low against the rock's strength: the bonds are made at this state
recorders: [{kind: series, every: 1000}]
phases:
  - name: settle
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-4, servo_tolerance: 0.01, max_steps: 200000}
    zero_velocities: true
    save_specimen: specimen.h5
