# The double flaw (horizontal above, inclined below) over the lower flaw's inclination, 0–90° in 15° steps,
# with both laws on identical specimens, over seeds 1–5: strength, initiation and coalescence against the angle.
#   rockdem sweep scenarios/flaws/double_flaw_sweep.yaml --jobs 2
sweep: double_flaw_angles
description: Two open flaws (10 mm, aperture 2 mm), the lower one at 0–90°, jiang_bond and parallel_bond, seeds 1–5, 827 discs.
scenario: double_flaw.yaml
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, coalescence_stress, coalescence_category, young_modulus, macro_cracks,
          fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress, coalescence_stress], by: law}
