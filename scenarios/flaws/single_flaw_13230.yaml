# The single flaw at 45° on the 13,230-disc specimen (r_min 0.15 mm, a quarter of the shipped disc size): the same
# 12 mm flaw and 2 mm aperture, both laws, seeds 1–3; a flaw about 30 mean disc diameters long.
#   rockdem sweep scenarios/flaws/single_flaw_13230.yaml --jobs 2
sweep: single_flaw_45deg_13230
description: One open flaw (12 mm, aperture 2 mm) at 45°, jiang_bond and parallel_bond, seeds 1–3, 13,230 discs.
scenario: single_flaw.yaml
set: [vars.r_min=0.15mm, vars.r_max=0.249mm, vars.angle=45deg]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
seeds: ["1", "2", "3"]
figures: [peak_stress, first_crack_stress, first_crack_type, young_modulus, macro_cracks, fragments, largest_fragment_share]
