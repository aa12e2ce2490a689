# single_flaw_sweep.yaml on the 3,308-disc specimen (r_min 0.3 mm, half the disc size): the same 12 mm flaw with
# its 2 mm aperture, the same law sets, a flaw about 15 mean disc diameters long instead of 7.5.
#   rockdem sweep scenarios/flaws/single_flaw_sweep_3308.yaml --jobs 2
sweep: single_flaw_angles_3308
description: One open flaw (12 mm, aperture 2 mm) at 0–90°, jiang_bond and parallel_bond, seeds 1–5, 3,308 discs.
scenario: single_flaw.yaml
set: [vars.r_min=0.3mm, vars.r_max=0.498mm]
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, young_modulus, macro_cracks, fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress], by: law}
