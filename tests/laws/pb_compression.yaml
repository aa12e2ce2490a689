# Parallel bond in compression is bi-modular: the linear part adds kn, F = (kn + k̄n·Ā)·δ = 2.1e8 N/m · δ
# (2.1 N per step), and the bond never fails in compression.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
contact_test:
  radius: 1 mm
  path: [{normal: -1 um, steps: 100}]
expect:
  tol_rel: 1.0e-9
  runs:
    - {no_break: true, samples: [{step: 51, normal_force: 105}]}
