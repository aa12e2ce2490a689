# Linear contact with rrlinear rolling resistance: k_r = ks·R², R = r1·r2/(r1 + r2) = 0.5 mm, and
# |M| ≤ μ_r·R·F_n = 0.1 · 0.5 mm · 60 N = 3e-3 N·m.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: linear, kn: 1.0e7, ks: 4.0e6, friction: 0.5, rolling: rrlinear, rolling_friction: 0.1}
contact_test:
  radius: 1 mm
  bond: false
  path: [{normal_force: 60 N}, {rotation: 0.05 rad, steps: 500}]
expect:
  tol_rel: 1.0e-6
  runs:
    - {no_break: true, last: {moment: 3.0e-3}}
