# Jiang bond, compression: 1 N per step up to R_c = σ_c·B·t = 200 N, then an unbonded contact: unloaded past
# the starting point, it carries no tension.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal: -30 um, steps: 300}, {normal: 40 um, steps: 400}]
expect:
  tol_abs: 1.01
  runs:
    - break_mode: compression
      break_step: 201
      break_normal_force: 200
      samples: [{step: 101, normal_force: 100}]
      last: {normal_force: 0}
