sweep: ldb_suite_clumps_seeds
description: The Lac du Bonnet suite on two-disc clumps (suite_clumps.yaml), jiang_bond_clumps, seeds 1–5.
scenario: suite_clumps.yaml
axes:
  - {key: law, values: [jiang_bond_clumps]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, direct_tensile_strength, friction_angle, cohesion]
slurm: {time: "01:00:00"}
