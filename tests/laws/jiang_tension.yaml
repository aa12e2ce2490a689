# Jiang bond, tension: F_n = −kn·u (kn = 1e7 N/m, 0.1 N per step), breaks at −R_t = −σ_t·B·t = −20 N; no
# tension afterwards.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal: 4 um, steps: 400}]
expect:
  tol_abs: 0.11
  runs:
    - break_mode: tension
      break_step: 201
      break_normal_force: -20
      samples: [{step: 101, normal_force: -10}]
      last: {normal_force: 0}
