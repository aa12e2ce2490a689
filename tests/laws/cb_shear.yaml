# Contact bond: no slip while bonded (0.04 N per step) until F_c^s = 30 N; at zero normal force the broken
# contact then carries no shear.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: contact_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, normal_strength: 50 N, shear_strength: 30 N}
contact_test:
  radius: 1 mm
  path: [{shear: 10 um, steps: 1000}]
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_step: 751, break_shear_force: 30, last: {shear_force: 0}}
