# A small bonded uniaxial test for the xdmf recorder's test (tests/python/test_xdmf.py): about 275 discs packed
# by radius expansion, bonded with jiang_bond, loaded between platens until some bonds have broken.
name: xdmf_uniaxial
seed: 3
material: {density: 2630 kg/m^3}
contact_law: {name: jiang_bond, modulus: 60 GPa, stiffness_ratio: 2.5, tensile_strength: 20 MPa,
              compressive_strength: 400 MPa, shear_strength: 60 MPa, rolling_factor: 1.0, friction: 0.5,
              strength_scatter: normal, scatter_cv: 0.2}
specimen: {packer: radius_expansion, width: 15 mm, height: 30 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 1 MPa}
recorders:
  - {kind: series, every: 100}
  - {kind: xdmf, every: 200}
phases:
  - name: bond
    modifiers: [{kind: bond_installer, gap: 0.05 mm}, {kind: remove_walls, walls: [left, right]}]
    stop: {equilibrium: 1.0e-3, max_steps: 20000}
    zero_velocities: true
  - name: load
    controllers: [{kind: platen, walls: [top, bottom], velocity: 0.2 m/s}]
    stop: {peak_drop: 0.3, axial_strain: 0.01}
