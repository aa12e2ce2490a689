# double_flaw_sweep.yaml on the 13,230-disc specimen (r_min 0.15 mm, a quarter of the disc size): the same two
# 10 mm flaws with their 2 mm aperture and positions, the shipped law (jiang_bond) only, seeds 1–3; the 60° point
# with both laws is double_flaw_13230.yaml.
#   rockdem sweep scenarios/flaws/double_flaw_sweep_13230.yaml --jobs 2
sweep: double_flaw_angles_13230
description: Two open flaws (10 mm, aperture 2 mm), the lower one at 0–90°, jiang_bond, seeds 1–3, 13,230 discs.
scenario: double_flaw.yaml
set: [vars.r_min=0.15mm, vars.r_max=0.249mm, law=jiang_bond]
axes:
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
seeds: ["1", "2", "3"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks,
          fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress, coalescence_stress]}
