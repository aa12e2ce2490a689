# Jiang bond, combined shear and rolling with the elliptic interaction: it breaks when
# (F_s/R_s)² + (M/R_r)² = 1, here after about 1385 steps of 0.02 N and 4.17e-6 N·m, before either alone.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, rolling_strength: shear_proportional, admissible: false, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0, interaction: elliptic}
contact_test:
  radius: 1 mm
  path: [{normal_force: 60.9 N}, {shear: 20 um, rotation: 0.02 rad, steps: 4000}]
expect:
  tol_rel: 0.002
  runs:
    - {break_mode: combined, break_shear_force: 27.7013, break_moment: 5.771098e-03}
