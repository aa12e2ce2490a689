# The tutorial's rock (scenarios/tutorial/README.md): a jiang_bond set to start your own from, not a calibrated
# one. It is laws/jiang_bond.yaml of Lac du Bonnet granite (scenarios/ldb/laws/) with a weaker cement and a rougher
# broken contact, every value inside the physical bounds of its bonds (contact_laws/README.md §4; `rockdem check`
# refuses a set outside them). Change a value, run `rockdem check`, and the tests below use it.
description: the tutorial's rock, a weaker crystalline rock (jiang_bond, not calibrated)
contact_law:
  name: jiang_bond
  modulus: 100 GPa              # E_b = kn/t, the stiffness of the cement between two grains
  stiffness_ratio: 2.0          # kn / ks
  width_factor: 1.0             # B = r̄: the cement strip as wide as the bounds allow
  tensile_strength: 120 MPa     # σ_t of the cement strip (R_t = σ_t·B·t)
  compressive_strength: 2000 MPa  # σ_c of the strip
  shear_strength: 200 MPa       # peak of the log envelope, under the strip's Coulomb shear capacity at every F_n
  envelope: log
  rolling_strength: plastic
  rolling_factor: 1.0           # R_r = M_p(F_n), the strip's fully plastic moment (the bound)
  friction: 0.7                 # residual friction of a broken grain contact
  rolling_residual: 3.0         # a broken bond keeps its width as a flat contact: |M| ≤ F_n·B/2 (the bound)
  unbonded_fraction: 0.3        # 30 % of the touching grain pairs carry no cement (pre-existing micro-cracks)
  strength_scatter: normal
  scatter_cv: 0.2               # each bond's strengths scatter by 20 % about the values above
