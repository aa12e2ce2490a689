# jiang_bond with the Mohr–Coulomb envelope (R_s = c_b·B·t + F_n·tan φ_b, capped at R_c): the same law with a
# linear instead of a logarithmic normal-force dependence, calibrated the same way (coordinate search, discs
# r_min 0.6 mm). What it gives on the shipped specimens (seed 1): E 72.4 GPa, ν 0.92, UCS 209 MPa, σ_ci/UCS
# 0.47, Brazilian 9.2 MPa, direct tension 7.1 MPa, φ 53.1°, c 37.9 MPa, σc/σt 22.6 (Brazilian) and 29.4
# (direct). Out of band: ν (early lateral damage) and φ (5.9° short). Seeds 2–4 give UCS
# 193–219 MPa and E 42–67 GPa: E is measured where the damage has begun, so it scatters.
description: jiang_bond (Mohr–Coulomb envelope) calibrated to Lac du Bonnet granite
contact_law:
  # Outside the physical bounds of its bonds (contact_laws/README.md §4): kept to reproduce the earlier
  # calibration, which bought its UCS with a moment strength no cement strip of these strengths can carry.
  admissible: false
  rolling_strength: shear_proportional   # R_r = ρ_r·B·R_s, the earlier form
  name: jiang_bond
  modulus: 165 GPa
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
