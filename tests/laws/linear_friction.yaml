# Linear contact: elastic shear (0.04 N per step) until |F_s| = μ·F_n = 25 N at F_n = 50 N, then sliding.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: linear, kn: 1.0e7, ks: 4.0e6, friction: 0.5}
contact_test:
  radius: 1 mm
  bond: false
  path: [{normal_force: 50 N}, {shear: 20 um, steps: 2000}]
expect:
  tol_abs: 1.0e-6
  runs:
    - {no_break: true, last: {normal_force: 50, shear_force: 25}}
