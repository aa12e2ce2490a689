# Parallel bond, pure shear: F_s = k̄s·Ā·s, k̄s = k̄n/2.5 (0.8 N per step); breaks at s_f = τ̄c/k̄s = 5 µm,
# F = τ̄c·Ā = 400 N (PC2004 criterion).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa}
contact_test:
  radius: 1 mm
  path: [{shear: 10 um, steps: 1000}]
expect:
  tol_abs: 0.81
  runs:
    - {break_mode: shear, break_step: 501, break_shear_force: 400, samples: [{step: 251, shear_force: 200}]}
