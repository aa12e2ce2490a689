# double_flaw_sweep.yaml on the 3,308-disc specimen (r_min 0.3 mm, half the disc size): the same two 10 mm flaws
# with their 2 mm aperture and positions, the same law sets.
#   rockdem sweep scenarios/flaws/double_flaw_sweep_3308.yaml --jobs 2
sweep: double_flaw_angles_3308
description: Two open flaws (10 mm, aperture 2 mm), the lower one at 0–90°, jiang_bond and parallel_bond, seeds 1–5, 3,308 discs.
scenario: double_flaw.yaml
set: [vars.r_min=0.3mm, vars.r_max=0.498mm]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks,
          fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress, coalescence_stress], by: law}
