# Jiang bond with the thin-bond envelope: R_s = R_s0·√((F_n + R_t)/R_t), R_s0 = τ·B·t = 15 N (the strength at
# F_n = 0), R_t = 20 N (0.04 N of shear per step); afterwards |F_s| = μ·F_n (0 in tension).
#   F_n = −15: 7.5 N   10: 18.3712 N   60.9: 30.1683 N   150: 43.7321 N
# τ = 1.5 MPa keeps it inside the strip's Coulomb capacity: the √ rises with an infinite slope at −R_t, so a
# thin bond is admissible only while τ² ≤ 4·σ_t·tan φ·(c − σ_t·tan φ) (contact_laws/README.md §4).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 1.5 MPa, envelope: thin, friction: 0.5, rolling_residual: 1.0}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {shear: 30 um, steps: 3000}]
  family: {normal_force: [-15.0, 10.0, 60.9, 150.0]}
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_normal_force: -15.0, break_shear_force: 7.5000, last: {shear_force: 0.0000}}
    - {break_mode: shear, break_normal_force: 10.0, break_shear_force: 18.3712, last: {shear_force: 5.0000}}
    - {break_mode: shear, break_normal_force: 60.9, break_shear_force: 30.1683, last: {shear_force: 30.4500}}
    - {break_mode: shear, break_normal_force: 150.0, break_shear_force: 43.7321, last: {shear_force: 75.0000}}
