# jiang_bond with the Mohr–Coulomb envelope (R_s = c_b·B·t + F_n·tan φ_b, capped at R_c): the same law with a
# linear instead of a logarithmic normal-force dependence, calibrated the same way (coordinate search, discs
# r_min 0.6 mm). What it gives on the shipped specimens (seed 1): E 59.6 GPa, ν 0.99, UCS 211 MPa, σ_ci/UCS
# 0.46, Brazilian 8.2 MPa, direct tension 7.1 MPa, φ 56.1°, c 32.2 MPa, σc/σt 25.6 (Brazilian) and 29.8
# (direct). Out of band: E (14 % low) and ν.
description: jiang_bond (Mohr–Coulomb envelope) calibrated to Lac du Bonnet granite
contact_law:
  name: jiang_bond
  modulus: 140 GPa
  stiffness_ratio: 2.0
  width_factor: 1.0
  tensile_strength: 37 MPa
  compressive_strength: 3000 MPa
  shear_strength: 200 MPa       # the bond cohesion c_b
  bond_friction_angle: 45 deg   # φ_b
  rolling_factor: 2.98
  envelope: mohr_coulomb
  friction: 1.0
  rolling_residual: 1.0
  strength_scatter: normal
  scatter_cv: 0.2
