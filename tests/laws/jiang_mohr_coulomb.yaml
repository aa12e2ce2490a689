# Jiang bond with the mohr_coulomb envelope: R_s = c_b·B·t + F_n·tan φ_b = 40 N + 50 N·tan 30° = 68.8675 N.
# Its strength at −R_t is c_b·B·t − R_t·tan φ_b > 0: outside the strip's Coulomb capacity there (a closed-form check).
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: jiang_bond, admissible: false, kn: 1.0e7, ks: 4.0e6, width_factor: 1.0, tensile_strength: 2 MPa, compressive_strength: 20 MPa, shear_strength: 4 MPa, rolling_factor: 0.2, friction: 0.5, rolling_residual: 1.0, envelope: mohr_coulomb, bond_friction_angle: 30 deg}
contact_test:
  radius: 1 mm
  path: [{normal_force: 50 N}, {shear: 30 um, steps: 3000}]
expect:
  tol_abs: 0.05
  runs:
    - {break_mode: shear, break_shear_force: 68.8675}
