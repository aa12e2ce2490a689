# parallel_bond for Lac du Bonnet granite modelled with rigid two-disc clumps (scenarios/ldb/specimen_clumps.yaml),
# the start of calibrate_parallel_bond_clumps.yaml: laws/parallel_bond.yaml with both moduli scaled by 69/122, the
# factor laws/jiang_bond_clumps.yaml took (clumps have more contacts per body, so the same springs make a stiffer
# specimen). The parallel bond's own measurement on clumps (E 116 GPa at 92 and 62 GPa, measured/clumps/README.md)
# would give 69/116; the calibration frees both moduli, so the start only sets where it begins. Strengths, their
# scatter and the bond radius are the disc set's. Not calibrated: the calibration from it (18 points, best objective
# 62.5: UCS 107 ± 3 MPa, DT 11.0 ± 0.9 MPa, φ 38°) is in scenarios/ldb/measured/clumps/README.md.
description: parallel_bond on two-disc clumps (specimen_clumps.yaml), the disc set with both moduli scaled by 69/122
contact_law:
  name: parallel_bond
  modulus: 52 GPa             # E_c of the grains' linear contact beside the bond (92 GPa × 69/122)
  stiffness_ratio: 2.5        # kn/ks of that contact
  friction: 0.5               # its Coulomb friction, before and after the bond breaks
  bond_modulus: 35 GPa        # Ē_c, the cement's modulus (62 GPa × 69/122)
  bond_stiffness_ratio: 2.5   # k̄n/k̄s of the cement
  radius_multiplier: 1.0      # R̄ = r̄: the bond as wide as the smaller grain allows (the bound)
  tensile_strength: 235 MPa   # σ̄_c, the cement's tensile strength (mean)
  shear_strength: 157 MPa     # τ̄_c, its shear strength (mean)
  strength_scatter: normal    # each bond's strengths drawn about the means …
  scatter_cv: 0.23            # … with a coefficient of variation of 36 / 157, as in the PFC2D set
