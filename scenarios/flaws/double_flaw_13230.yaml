# The double flaw with the lower flaw at 60° on the 13,230-disc specimen (r_min 0.15 mm): the same two 10 mm flaws,
# 2 mm aperture and positions, both laws, seeds 1–3.
#   rockdem sweep scenarios/flaws/double_flaw_13230.yaml --jobs 2
sweep: double_flaw_60deg_13230
description: Two open flaws (10 mm, aperture 2 mm), the lower one at 60°, jiang_bond and parallel_bond, seeds 1–3, 13,230 discs.
scenario: double_flaw.yaml
set: [vars.r_min=0.15mm, vars.r_max=0.249mm, vars.angle=60deg]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
seeds: ["1", "2", "3"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks,
          fragments, largest_fragment_share]
