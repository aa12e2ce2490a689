# The single open flaw at 0–90° from the horizontal in 15° steps, with both laws on identical specimens
# (the same packing, the same flaw), over seeds 1–5: strength and crack initiation against the angle.
#   rockdem sweep scenarios/flaws/single_flaw_sweep.yaml --jobs 2
# sweep.md tables every figure (mean ± sd over the seeds), sweep.svg plots them; each point's folder has its
# report.md, cracks.csv and crack maps. The intact specimen's figures: scenarios/ldb/uniaxial.yaml.
sweep: single_flaw_angles
description: One open flaw (12 mm, aperture 2 mm) at 0–90°, jiang_bond and parallel_bond, seeds 1–5, 827 discs.
scenario: single_flaw.yaml
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.angle, from: 0 deg, to: 90 deg, step: 15 deg}
seeds: ["1", "2", "3", "4", "5"]
figures: [peak_stress, first_crack_stress, first_crack_type, young_modulus, macro_cracks, fragments, largest_fragment_share]
plot: {x: vars.angle, y: [peak_stress, first_crack_stress], by: law}
