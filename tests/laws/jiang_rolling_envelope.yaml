# Jiang bond, rolling at held normal forces: k_m = kn·B²/12 = 0.833 N·m/rad (8.3e-6 N·m per step), breaks at
# R_r(F_n) = ρ_r·B·R_s(F_n); afterwards |M| = ζ·F_n·B/6 (the rotation goes on long enough to reach it).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, rolling_strength: shear_proportional, admissible: false, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {rotation: 0.05 rad, steps: 5000}]
  family: {normal_force: [10.0, 60.9, 150.0]}
expect:
  tol_abs: 1.0e-5
  runs:
    - {break_mode: rolling, break_moment: 5.908349e-03, last: {moment: 1.666667e-03}}
    - {break_mode: rolling, break_moment: 7.999999e-03, last: {moment: 1.015000e-02}}
    - {break_mode: rolling, break_moment: 4.332541e-03, last: {moment: 2.500000e-02}}
