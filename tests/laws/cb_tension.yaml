# Contact bond: tension is carried (0.1 N per step) until F_c^n = 50 N; then no tension.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: contact_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, normal_strength: 50 N, shear_strength: 30 N}
contact_test:
  radius: 1 mm
  path: [{normal: 8 um, steps: 800}]
expect:
  tol_abs: 0.11
  runs:
    - {break_mode: tension, break_step: 501, break_normal_force: -50, last: {normal_force: 0}}
