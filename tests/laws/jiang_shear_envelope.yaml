# Jiang bond, shear at held normal forces: breaks at R_s(F_n) = R_s,max·e·χ·ln(1/χ), χ = (F_n + R_t)/(R_c + R_t),
# R_s,max = τ·B·t = 40 N, R_t = 20 N, R_c = 200 N (0.04 N per step); afterwards |F_s| = μ·F_n (0 in tension).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {shear: 30 um, steps: 3000}]
  family: {normal_force: [-15.0, 10.0, 60.9, 150.0]}
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_normal_force: -15.0, break_shear_force: 9.3514, last: {shear_force: 0.0000}}
    - {break_mode: shear, break_normal_force: 10.0, break_shear_force: 29.5417, last: {shear_force: 5.0000}}
    - {break_mode: shear, break_normal_force: 60.9, break_shear_force: 40.0000, last: {shear_force: 30.4500}}
    - {break_mode: shear, break_normal_force: 150.0, break_shear_force: 21.6627, last: {shear_force: 75.0000}}
