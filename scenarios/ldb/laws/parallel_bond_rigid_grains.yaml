# parallel_bond for Lac du Bonnet granite modelled with rigid 2.5 mm grains (suite_rigid_grains.yaml: every Voronoi
# grain of the disc specimen one rigid clump, bonds on grain boundaries only), the start of
# calibrate_parallel_bond_rigid_grains.yaml: the best point of the clump calibration (calibrate_parallel_bond_clumps,
# eval 15, rounded), since a 2.5 mm grain at 827 discs holds about two discs, as a two-disc clump does. Not calibrated
# for these grains: the calibration from it (16 points, best objective 40.0: UCS 148 ± 15 MPa, DT 6.9 ± 0.9 MPa,
# φ 48.5°) is in scenarios/ldb/measured/rigid_grains/README.md.
description: parallel_bond on rigid 2.5 mm grains, the clump calibration's best point
contact_law:
  name: parallel_bond
  modulus: 42 GPa             # E_c of the grains' linear contact beside the bond
  stiffness_ratio: 2.5        # kn/ks of that contact
  friction: 0.5               # its Coulomb friction, before and after the bond breaks
  bond_modulus: 48 GPa        # Ē_c, the cement's modulus
  bond_stiffness_ratio: 2.5   # k̄n/k̄s of the cement
  radius_multiplier: 1.0      # R̄ = r̄: the bond as wide as the smaller grain allows (the bound)
  tensile_strength: 52 MPa    # σ̄_c, the cement's tensile strength (mean)
  shear_strength: 156 MPa     # τ̄_c, its shear strength (mean)
  strength_scatter: normal    # each bond's strengths drawn about the means …
  scatter_cv: 0.23            # … with a coefficient of variation of 36 / 157, as in the PFC2D set
