# double_flaw_sweep_3308.yaml with the packing varied instead of the bonds: five packings of the 3,308-disc
# specimen (`vars.packing_seed` 1–5, each built once by ../ldb/specimen.yaml and cached) bonded with bond seed 1,
# the lower flaw at 0–90°, both laws. The other sweeps vary the bond draws on one packing (packing 7).
#   rockdem sweep scenarios/flaws/double_flaw_sweep_3308_packings.yaml --jobs 2
sweep: double_flaw_angles_3308_packings
description: Two open flaws (10 mm, aperture 2 mm), the lower one at 0–90°, jiang_bond and parallel_bond, packings 1–5 (bond seed 1), 3,308 discs.
scenario: double_flaw.yaml
set: [vars.r_min=0.3mm, vars.r_max=0.498mm]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
  - {key: vars.packing_seed, values: [1, 2, 3, 4, 5]}
seeds: ["1"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks,
          fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress, coalescence_stress], by: law}
