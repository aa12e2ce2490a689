# The single flaw at 30°, 45° and 60° on the 13,230-disc specimen (r_min 0.15 mm, a quarter of the shipped disc
# size): the same 12 mm flaw and 2 mm aperture, the shipped law (jiang_bond) only, seeds 1–5 (the done-when's
# angles and seed count of the flawed-specimen issue); both laws at 45° with seeds 1–3 are single_flaw_13230.yaml.
#   rockdem sweep scenarios/flaws/single_flaw_sweep_13230.yaml --jobs 2
sweep: single_flaw_angles_13230
description: One open flaw (12 mm, aperture 2 mm) at 30°, 45° and 60°, jiang_bond, seeds 1–5, 13,230 discs.
scenario: single_flaw.yaml
set: [vars.r_min=0.15mm, vars.r_max=0.249mm, law=jiang_bond]
axes:
  - {key: vars.angle, from: 30 deg, to: 60 deg, step: 15 deg}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, young_modulus, macro_cracks, fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress]}
