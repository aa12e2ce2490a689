# single_flaw_sweep_13230.yaml with the packing varied instead of the bonds: five packings of the 13,230-disc
# specimen (`vars.packing_seed` 1–5, each built once by ../ldb/specimen.yaml and cached; 4–9 minutes each at
# one thread, two at once) bonded with bond seed 1, the flaw at 30°, 45° and 60°, the shipped law.
#   rockdem sweep scenarios/flaws/single_flaw_sweep_13230_packings.yaml --jobs 2
sweep: single_flaw_angles_13230_packings
description: One open flaw (12 mm, aperture 2 mm) at 30°, 45° and 60°, jiang_bond, packings 1–5 (bond seed 1), 13,230 discs.
scenario: single_flaw.yaml
set: [vars.r_min=0.15mm, vars.r_max=0.249mm, law=jiang_bond]
axes:
  - {key: vars.angle, from: 30 deg, to: 60 deg, step: 15 deg}
  - {key: vars.packing_seed, values: [1, 2, 3, 4, 5]}
seeds: ["1"]
figures: [peak_stress, first_crack_stress, first_crack_type, young_modulus, macro_cracks, fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress]}
