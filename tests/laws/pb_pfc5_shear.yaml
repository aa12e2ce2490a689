# Parallel bond with the PFC 5 shear criterion τ̄_c = c̄ − σ̄_n·tan φ̄. A closure of 0.238 µm puts 47.62 N on
# the bond (σ̄_n = −2.381 MPa) and 2.381 N on the linear part; with φ̄ = 30°, τ̄_c = 21.3746 MPa, so the bond
# breaks at τ̄_c·Ā = 427.49 N, plus the linear part's sliding share μ·2.381 N = 1.190 N: 428.68 N.
thickness: 10 mm
material: {density: 2700 kg/m^3}
contact_law: {name: parallel_bond, kn: 1.0e7, ks: 4.0e6, friction: 0.5, bond_modulus: 20 GPa, bond_stiffness_ratio: 2.5, radius_multiplier: 1.0, tensile_strength: 10 MPa, shear_strength: 20 MPa, shear_criterion: pfc5, bond_friction_angle: 30 deg}
contact_test:
  radius: 1 mm
  path: [{normal: -0.2380952 um, steps: 100}, {shear: 10 um, steps: 2000}]
expect:
  tol_abs: 0.45
  runs:
    - {break_mode: shear, break_shear_force: 428.683}
