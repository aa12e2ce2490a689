# Uniaxial compression of a small bonded specimen (about 480 discs, jiang_bond): packed by radius expansion
# at a low stress, bonded, side walls removed and relaxed, then loaded between platens until the stress has
# fallen 30 % below the peak. report.json / report.md hold E, ν, UCS, the marked stresses and the stages.
# The micro-parameters are not calibrated: this scenario shows the workflow, not Lac du Bonnet granite.
name: ucs_bonded
seed: 11
material: {density: 2630 kg/m^3}
contact_law:
  name: jiang_bond
  modulus: 60 GPa
  stiffness_ratio: 2.5
  tensile_strength: 20 MPa
  compressive_strength: 400 MPa
  shear_strength: 80 MPa
  friction: 0.5
packing_contact_law: {friction: 0.1}
specimen: {packer: radius_expansion, width: 20 mm, height: 40 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 1 MPa}
recorders:
  - {kind: series, every: 200}
  - {kind: report, phase: load, every: 50}
phases:
  - name: bond_and_relax
    modifiers:
      - {kind: bond_installer, gap: 0.01 mm}
      - {kind: remove_walls, walls: [left, right]}
    stop: {equilibrium: 1.0e-3, max_steps: 100000}
    zero_velocities: true
    save_specimen: specimen.h5
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.05 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.03}
