# jiang_bond with its log envelope, calibrated to Lac du Bonnet granite by a coordinate search over modulus,
# stiffness ratio, strengths, rolling factor and residual friction on the suite's uniaxial, 20 MPa biaxial,
# direct tension and Brazilian tests (discs r_min 0.6 mm), weighting each figure by its calibration band.
# What it gives on the shipped specimen (r_min 0.4 mm, scenarios/ldb/suite.yaml): see JB_FIGURES.
description: jiang_bond (log envelope) calibrated to Lac du Bonnet granite
contact_law:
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
