# Linear contact with jiang2005 rolling resistance: k_m = kn·B²/12, B = β_r·r̄ = 1 mm, and |M| ≤ F_n·B/6 =
# 0.01 N·m at F_n = 60 N.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: linear, kn: 1.0e7, ks: 4.0e6, friction: 0.5, rolling: jiang2005, rolling_width_factor: 1.0}
contact_test:
  radius: 1 mm
  bond: false
  path: [{normal_force: 60 N}, {rotation: 0.01 rad, steps: 100}, {rotation: 0.04 rad, steps: 400}]
expect:
  tol_rel: 1.0e-6
  runs:
    - {no_break: true, last: {moment: 0.01}}
