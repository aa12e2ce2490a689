# The shipped jiang_bond set on the main job at three resolutions (discs about 827, 3,300 and 13,200; the same
# r_max/r_min = 1.66), seeds 1–5: how far the macro figures depend on the disc size. One packing per resolution
# (`vars.packing_seed`, 7 by default); the seeds draw the bonds' strength scatter and which pairs stay unbonded.
# Building the finest specimen takes 10–15 minutes, each of its runs about 3 minutes of CPU.
# The measured table: scenarios/ldb/measured/resolution_sweep/.
#   rockdem sweep scenarios/ldb/resolution_sweep.yaml --jobs 2
sweep: ldb_resolution
description: jiang_bond on the main job at r_min 0.6, 0.3 and 0.15 mm, seeds 1–5.
scenario: uniaxial.yaml
combine: zip
axes:
  - {key: vars.r_min, values: [0.6 mm, 0.3 mm, 0.15 mm]}
  - {key: vars.r_max, values: [0.996 mm, 0.498 mm, 0.249 mm]}
seeds: ["1", "2", "3", "4", "5"]
figures: [particles, young_modulus, poisson_ratio, young_modulus_interior, poisson_ratio_interior, ucs, sigma_ci, sigma_cd]
plot: {x: vars.r_min, y: [ucs, young_modulus]}
slurm: {time: "01:00:00"}
