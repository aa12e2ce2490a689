# Jiang bond, rolling at held normal forces with the admissible rolling strength (the default): R_r = ρ_r·M_p(F_n),
# M_p = (F_n + R_t)·(B − a)/2 with a/B = χ = (F_n + R_t)/(R_c + R_t) (contact_laws/README.md §3.3, §4).
# B = 1 mm, t = 10 mm: R_t = 20 N, R_c = 200 N; ρ_r = 0.5. k_m = kn·B²/12 = 0.833 N·m/rad (8.3e-6 N·m per step).
#   F_n = 10 N:   χ = 0.13636, M_p = 0.0129545 N·m, R_r = 6.47727e-3;   residual ζ·F_n·B/6 = 1.66667e-3
#   F_n = 60.9 N: χ = 0.36773, M_p = 0.0255754 N·m, R_r = 1.27877e-2;   residual 1.01500e-2
#   F_n = 150 N:  χ = 0.77273, M_p = 0.0193182 N·m, R_r = 9.65909e-3;   residual 2.5e-2 (above R_r: the moment
#                 climbs on to the residual cap after the break)
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 1 MPa, rolling_factor: 0.5, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {rotation: 0.05 rad, steps: 5000}]
  family: {normal_force: [10.0, 60.9, 150.0]}
expect:
  tol_abs: 1.0e-5
  runs:
    - {break_mode: rolling, break_moment: 6.477273e-03, last: {moment: 1.666667e-03}}
    - {break_mode: rolling, break_moment: 1.278772e-02, last: {moment: 1.015000e-02}}
    - {break_mode: rolling, break_moment: 9.659091e-03, last: {moment: 2.500000e-02}}
