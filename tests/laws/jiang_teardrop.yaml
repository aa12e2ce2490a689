# Jiang bond with the thick-bond (teardrop) envelope: R_s = R_s,max·h(χ), h = χ·(1 − χ)^b/(χ_p·(1 − χ_p)^b),
# b = (1 − χ_p)/χ_p, χ = (F_n + R_t)/(R_c + R_t); χ_p = 0.3 (b = 7/3), R_s,max = 40 N, R_t = 20 N, R_c = 200 N.
#   F_n = −15: 6.6013 N   10: 29.6834 N   60.9: 38.6675 N (near the peak, χ = 0.368)   150: 7.4647 N
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, envelope: teardrop, envelope_peak: 0.3, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {shear: 30 um, steps: 3000}]
  family: {normal_force: [-15.0, 10.0, 60.9, 150.0]}
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_normal_force: -15.0, break_shear_force: 6.6013, last: {shear_force: 0.0000}}
    - {break_mode: shear, break_normal_force: 10.0, break_shear_force: 29.6834, last: {shear_force: 5.0000}}
    - {break_mode: shear, break_normal_force: 60.9, break_shear_force: 38.6675, last: {shear_force: 30.4500}}
    - {break_mode: shear, break_normal_force: 150.0, break_shear_force: 7.4647, last: {shear_force: 75.0000}}
