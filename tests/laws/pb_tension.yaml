# Parallel bond, tension at zero overlap (the linear part carries nothing): F = k̄n·Ā·u with k̄n = Ē/(r1 + r2)
# = 1e13 Pa/m, Ā = 2R̄t = 2e-5 m² (1 N per step); breaks at u_f = σ̄c·L/Ē = 1 µm, peak 2σ̄c·R̄·t = 200 N.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
contact_test:
  radius: 1 mm
  path: [{normal: 2 um, steps: 400}]
expect:
  tol_abs: 1.01
  runs:
    - {break_mode: tension, break_step: 201, break_normal_force: -200, samples: [{step: 101, normal_force: -100}], last: {normal_force: 0}}
