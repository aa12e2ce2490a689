# The Brazilian disc packed against its circle: the discs of specimen_disc.yaml grown by radius expansion inside
# a rigid circle of D = 30.2 mm (the diameter the carved disc of specimen_disc.yaml measures), their radii
# scaled together to the installation stress, then floater elimination at that stress. Every
# rim disc then touches the circle, where the carved rim lies up to a disc's radius inside it: the ISRM's
# curved jaws can bear on an arc of the disc. The circle's halves, walls `top` and `bottom`, stay with the
# specimen: brazilian_circle.yaml makes them flat platens, brazilian_circle_jaws.yaml jaws.
name: ldb_specimen_disc_circle
seed: $packing_seed
material: {density: 2630 kg/m^3}
vars:
  packing_seed: 7         # the packing's draws; the tests pass their own packing_seed, 7 by default
  r_min: 0.6 mm
  r_max: 0.996 mm
  diameter: 30.2 mm       # the circle's; the Brazilian disc's diameter D
  installation_stress: 0.1 MPa
  bond_gap: 0.01 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: circle_expansion
  diameter: $diameter
  r_min: $r_min
  r_max: $r_max
  porosity: 0.16
  stress: $installation_stress
recorders: [{kind: series, every: 1000}]
phases:
  # Inside the circle the floaters modifier holds the installation stress by scaling the radii together, as the
  # packer installed it (a servo cannot move a circle's arcs).
  - name: floaters
    modifiers: [{kind: floaters, min_contacts: 3, gap: $bond_gap, stress: $installation_stress}]
    stop: {equilibrium: 1.0e-4, max_steps: 200000}
    zero_velocities: true
    save_specimen: specimen.h5
