# parallel_bond (Potyondy & Cundall 2004) calibrated to the E and UCS of Lac du Bonnet granite, starting from
# the PFC2D set commonly quoted for this rock (contact and bond moduli 62 GPa, σ̄_c = τ̄_c = 157 ± 36 MPa) by
# a coordinate search on E, ν and UCS (discs r_min 0.6 mm). What it gives on the shipped specimens (seed 1):
# E 71.2 GPa, ν 0.31, UCS 197 MPa, σ_ci/UCS 0.70, Brazilian 11.2 MPa, direct tension 60.2 MPa, φ 33.0°,
# c 54.4 MPa, σc/σt 17.6 (Brazilian) and 3.3 (direct tension): the flat envelope and the low ratio of
# compressive to direct tensile strength known of the plain BPM.
# The Brazilian figures above are the carved disc's, loaded off its axis; on the suite's Brazilian test now (the
# disc packed against its circle, in the ISRM jaws) this set gives 39.9 ± 4.7 MPa (seeds 1–5).
description: parallel_bond calibrated to the E and UCS of Lac du Bonnet granite
contact_law:
  name: parallel_bond
  modulus: 92 GPa             # E_c of the linear contact beside the bond
  stiffness_ratio: 2.5
  friction: 0.5
  bond_modulus: 62 GPa        # Ē_c
  bond_stiffness_ratio: 2.5
  radius_multiplier: 1.0
  tensile_strength: 235 MPa   # σ̄_c (mean)
  shear_strength: 157 MPa     # τ̄_c (mean)
  strength_scatter: normal
  scatter_cv: 0.23            # 36 / 157, as in the PFC2D set
