# THE EARLIER SET, NOT PHYSICALLY ADMISSIBLE (run with admissible: false): kept so that its figures can be
# reproduced and compared. jiang_bond with its log envelope, calibrated to Lac du Bonnet granite by a coordinate search over modulus,
# stiffness ratio, strengths, rolling factor and residual friction on the suite's uniaxial, 20 MPa biaxial,
# direct tension and Brazilian tests (discs r_min 0.6 mm), weighting each figure by its calibration band.
# What it gives on the shipped specimens (r_min 0.6 mm, scenarios/ldb/suite.yaml, seed 1): E 69.6 GPa, ν 0.68,
# UCS 214 MPa, σ_ci/UCS 0.50, Brazilian 8.6 MPa, direct tension 9.9 MPa, φ 51.7°, c 37.8 MPa, σc/σt 25.0
# (Brazilian) and 21.7 (direct). In band: E, UCS, σ_ci/UCS, Brazilian, σc/σt. Out: ν and the direct tensile
# strength (early lateral damage), φ (7° short). The UCS moves ±14 % with the seed.
description: jiang_bond (log envelope), the earlier calibration, outside the physical bounds of its bonds
contact_law:
  # Outside the physical bounds of its bonds (contact_laws/README.md §4): kept to reproduce the earlier
  # calibration, which bought its UCS with a moment strength no cement strip of these strengths can carry.
  admissible: false
  rolling_strength: shear_proportional   # R_r = ρ_r·B·R_s, the earlier form
  name: jiang_bond
  modulus: 135 GPa              # kn = t·E
  stiffness_ratio: 1.2          # kn / ks
  width_factor: 1.0             # B = r̄
  tensile_strength: 50 MPa      # R_t = σ_t·B·t
  compressive_strength: 2011 MPa
  shear_strength: 700 MPa       # peak of the envelope, R_s,max = τ·B·t
  rolling_factor: 2.443         # R_r,max = ρ_r·B·R_s,max
  envelope: log
  friction: 1.2                 # residual friction after breakage
  rolling_residual: 1.0
  strength_scatter: normal
  scatter_cv: 0.2
