# jiang_bond for Lac du Bonnet granite as a rigid-grain model (suite_rigid_grains.yaml: every 2.5 mm Voronoi grain
# of the disc specimen one rigid clump, bonds only on grain boundaries). laws/jiang_bond.yaml with two changes:
# the residual friction from 1.0 to 0.5, and the bond modulus from 140 to 65 GPa. With friction 1.0 and 0.7 the
# rigid grains jam: the specimen dilates (ν above 3) and the stress climbs to 950 MPa by the 2 % strain window's
# end without a peak (seed 1, measured/rigid_grains/trials.csv); at 0.5 it peaks below 0.7 % strain. 0.5 is chosen
# for that reason, not from a measured grain-boundary friction: it is inside the admissible range of a residual
# friction (contact_laws/README.md §4) and below what rock surfaces in sliding usually show (0.6–0.85).
# Rigid grains stiffen the specimen (E 148 GPa at 140 GPa); 65 GPa (140 × 69/148) brings E to the granite's.
# Every strength, and every bound they keep (contact_laws/README.md §4), is the shipped set's. The start of
# calibrate_jiang_rigid_grains.yaml. Only at 827 discs (two to three discs a grain): on the 3,308-disc packing the
# same grains, eight discs each, jam at 0.5 as well (scenarios/ldb/measured/rigid_grains/README.md).
description: jiang_bond on rigid 2.5 mm Voronoi grains (suite_rigid_grains.yaml), the shipped admissible set with friction 0.5 and the bond modulus at 65 GPa
contact_law:
  name: jiang_bond
  modulus: 65 GPa               # kn = t·E_b: the cement's stiffness, lowered so that E is the granite's
  stiffness_ratio: 2.0          # kn / ks
  width_factor: 1.0             # B = r̄: the strip as wide as the bounds allow
  tensile_strength: 215.1 MPa   # σ_t of the cementing strip (R_t = σ_t·B·t)
  compressive_strength: 2000 MPa  # σ_c of the strip: crystalline grain contacts, not a weak cement
  shear_strength: 300 MPa       # peak of the log envelope, inside the strip's Coulomb line (c = √(σ_c·σ_t)/2)
  envelope: log                 # R_s(F_n) = R_s,max·e·χ·ln(1/χ), χ = (F_n + R_t)/(R_c + R_t): zero at ±the strip's strengths
  rolling_strength: plastic
  rolling_factor: 1.0           # R_r = M_p(F_n): the strip plastifies across its width before it breaks (the bound)
  friction: 0.5                 # residual friction of a broken or uncemented grain boundary (the jam at 0.7 sets it)
  rolling_residual: 3.0         # a broken bond keeps its width as a flat contact: |M| ≤ F_n·B/2 (the bound)
  unbonded_fraction: 0.3        # 30 % of the touching grain pairs carry no cement (pre-existing micro-cracks)
  strength_scatter: normal      # each bond's strengths scale by one factor drawn per bond
  scatter_cv: 0.2               # … with a 20 % coefficient of variation (grain-boundary variability)
