# The Lac du Bonnet box packed by gravity deposition, for comparing the homogeneity of the packers (scenarios/ldb/README.md,
# Specimen genesis): the discs rained in under an amplified gravity (2000 m/s^2, so that they settle in about a
# million steps; the weight only orders the deposit), the top wall brought down onto the heap, then
# the 0.1 MPa installation stress with gravity off.
name: ldb_specimen_deposition
seed: 7
material: {density: 2630 kg/m^3}
vars:
  r_min: 0.6 mm
  r_max: 0.996 mm
  bond_gap: 0.01 mm
contact_law: {name: linear, modulus: 60 GPa, stiffness_ratio: 2.5, friction: 0.1}
specimen:
  packer: gravity_deposition
  width: 31.7 mm
  height: 63.4 mm
  r_min: $r_min
  r_max: $r_max
  porosity: 0.19
  gravity: 2000 m/s^2
  stress: 0.1 MPa
  max_steps: 3000000    # the deposit and the installation each take about a million steps to come to rest
recorders:
  - {kind: specimen_report, gap: $bond_gap}
phases:
  - name: rest
    stop: {steps: 1}
    save_specimen: specimen.h5
