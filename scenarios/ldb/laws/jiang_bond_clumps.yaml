# jiang_bond for Lac du Bonnet granite modelled with rigid two-disc clumps (scenarios/ldb/specimen_clumps.yaml):
# laws/jiang_bond.yaml with one change, the bond modulus E_b from 140 to 79 GPa. Clumps raise the specimen's E
# from 77 to 127 GPa at the same bond stiffness (more contacts per body); 79 GPa (140 × 69/122, from a first
# measurement) brings it back near the granite's. Every strength, and every bound they keep (contact_laws/README.md §4), is the shipped
# set's. Measured with suite_clumps.yaml (seeds 1–5, 827 clumps of 1,654 member discs;
# scenarios/ldb/measured/clumps/README.md): E 71.8 ± 0.8 GPa, ν 0.23 ± 0.01, UCS 140 ± 5 MPa, direct tension
# 9.4 ± 2.0 MPa, φ 59.9 ± 2.1°; Brazilian 18.5 ± 3.2 MPa on specimen_disc_circle_clumps.yaml. Not calibrated:
# one point.
description: jiang_bond on two-disc clumps (specimen_clumps.yaml), the shipped admissible set with the bond modulus lowered to 79 GPa
contact_law:
  name: jiang_bond
  modulus: 79 GPa               # kn = t·E_b: the cement's stiffness, lowered from 140 GPa so that E is the granite's
  stiffness_ratio: 2.0          # kn / ks
  width_factor: 1.0             # B = r̄: the strip as wide as the bounds allow
  tensile_strength: 215.1 MPa   # σ_t of the cementing strip (R_t = σ_t·B·t)
  compressive_strength: 2000 MPa  # σ_c of the strip: crystalline grain contacts, not a weak cement
  shear_strength: 300 MPa       # peak of the log envelope, inside the strip's Coulomb line (c = √(σ_c·σ_t)/2)
  envelope: log
  rolling_strength: plastic
  rolling_factor: 1.0           # R_r = M_p(F_n): the strip plastifies across its width before it breaks (the bound)
  friction: 1.0                 # residual friction after breakage, the top of the admissible range
  rolling_residual: 3.0         # a broken bond keeps its width as a flat contact: |M| ≤ F_n·B/2 (the bound)
  unbonded_fraction: 0.3        # 30 % of the touching grain pairs carry no cement (pre-existing micro-cracks)
  strength_scatter: normal
  scatter_cv: 0.2
