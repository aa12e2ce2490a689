# Jiang bond with the constant envelope: R_s = R_s,max = 40 N whatever the normal force (here 150 N, where the
# log envelope would give 21.66 N).
# A constant strength does not vanish at −R_t, so it leaves the strip's Coulomb capacity there: run as a
# closed-form check of the law, not as an admissible set.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, admissible: false, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0, envelope: constant}
contact_test:
  radius: 1 mm
  path: [{normal_force: 150 N}, {shear: 30 um, steps: 3000}]
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_shear_force: 40}
