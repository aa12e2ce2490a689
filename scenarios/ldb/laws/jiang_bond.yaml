# jiang_bond for Lac du Bonnet granite inside every physical bound of its bonds (contact_laws/README.md §4).
# Made by: rockdem calibrate scenarios/ldb/calibrate_jiang_admissible.yaml --jobs 2
#   (COBYLA, 18 points, each the whole suite over seeds 1–5 on the 827-disc specimens, r_min 0.6 mm; best point
#   eval 4, objective 26.5; the table is in scenarios/ldb/measured/calibrate_jiang_admissible/result.md, where
#   the unbonded share is still named vars.unbonded_fraction, a scenario var when the search ran; it has since
#   become the law key below, drawn the same way).
# This file (σ_t rounded to 215.1 MPa), mean ± sd over seeds 1–5: E 76.8 ± 1.5 GPa, ν 0.32 ± 0.02, UCS 103 ± 5 MPa,
# Brazilian 11.2 ± 2.2 MPa, direct tension 8.0 ± 2.1 MPa, φ 55.9 ± 2.0°, σ_cd/UCS 0.85 (the search's own point:
# UCS 109 ± 7 MPa). The UCS is half the granite's: no admissible point
# of the search reached more than about 14 × its own direct tensile strength (scenarios/ldb/README.md says which bound binds).
# The search ran with the suite's Brazilian test of then, the carved disc (loaded off its axis); on the suite's
# test now, the disc packed against its circle in the ISRM jaws, this file's Brazilian is 14.5 ± 1.5 MPa and the
# search's objective 39.7 instead of 26.5. A second search against the suite now, from this set (the same command;
# 18 points, scenarios/ldb/measured/calibrate_jiang_admissible_2/), found nothing better beyond the noise of a
# five-seed objective (three points within 1.5 % of each other on every key scored 36.2, 38.1 and 40.9): its
# best, 36.2 at σ_t = 190 MPa, trades UCS (94 MPa) for the tensile strengths.
description: jiang_bond (log envelope, plastic rolling strength), physically admissible, calibrated to Lac du Bonnet granite
contact_law:
  name: jiang_bond
  modulus: 140 GPa              # kn = t·E_b: the bond's normal stiffness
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
