# jiang_bond inside every physical bound of its bonds (contact_laws/README.md §4), chosen by hand from the
# bounds: the law file scenarios/ldb/calibrate_jiang_admissible.yaml starts from (its result is jiang_bond.yaml).
description: jiang_bond, physically admissible (log envelope, plastic rolling strength)
contact_law:
  name: jiang_bond
  modulus: 100 GPa              # kn = t·E
  stiffness_ratio: 2.5          # kn / ks
  width_factor: 1.0             # B = r̄, the widest strip the bounds allow
  tensile_strength: 30 MPa      # σ_t of the strip: R_t = σ_t·B·t
  compressive_strength: 2000 MPa  # σ_c of the strip (crystalline grain contacts)
  shear_strength: 300 MPa       # peak of the log envelope; admissible while below ~530 MPa at these σ_t, σ_c
  envelope: log
  rolling_strength: plastic
  rolling_factor: 1.0           # R_r = M_p(F_n): the strip plastifies fully before it breaks (the bound)
  friction: 1.0                 # residual friction, the top of the admissible range
  rolling_residual: 3.0         # a broken bond keeps its width as a flat contact: |M| ≤ F_n·B/2
  strength_scatter: normal
  scatter_cv: 0.2
