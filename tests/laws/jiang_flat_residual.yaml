# Jiang bond whose broken bond keeps its width as a flat contact (interlocking option (a)): rolling_residual
# ζ = 3, so the residual moment is capped at ζ·F_n·B/6 = F_n·B/2, the admissible limit (contact_laws/README.md §4).
# The bond is that of jiang_rolling_plastic.yaml (R_r = 0.5·M_p(F_n), k_m = 0.8333 N·m/rad, B = 1 mm); the
# rotation of 0.05 rad brings the moment to k_m·θ = 0.041667 N·m where no cap stops it.
#   F_n = 10 N:   breaks at 6.47727e-3, falls to the cap F_n·B/2 = 5.0e-3
#   F_n = 60.9 N: breaks at 1.27877e-2, climbs on to the cap 3.045e-2
#   F_n = 150 N:  breaks at 9.65909e-3, the cap 7.5e-2 is never reached: ends at 4.16667e-2
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 1 MPa, rolling_factor: 0.5, friction: 0.5, rolling_residual: 3.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {rotation: 0.05 rad, steps: 5000}]
  family: {normal_force: [10.0, 60.9, 150.0]}
expect:
  tol_abs: 1.0e-5
  runs:
    - {break_mode: rolling, break_moment: 6.477273e-03, last: {moment: 5.000000e-03}}
    - {break_mode: rolling, break_moment: 1.278772e-02, last: {moment: 3.045000e-02}}
    - {break_mode: rolling, break_moment: 9.659091e-03, last: {moment: 4.166667e-02}}
