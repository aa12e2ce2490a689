# The Lac du Bonnet suite (six lab tests, φ fitted) with both laws over seeds 1–5: the seed spread of every
# suite figure in one table. On a laptop, or on a Slurm cluster with one flag:
#   rockdem sweep scenarios/ldb/suite_sweep.yaml --jobs 2
#   rockdem sweep scenarios/ldb/suite_sweep.yaml --engine slurm --partition short
sweep: ldb_suite_seeds
description: The Lac du Bonnet suite, jiang_bond and parallel_bond, seeds 1–5, 827-disc specimens.
scenario: suite.yaml
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
seeds: ["1", "2", "3", "4", "5"]
# The suite's report.json keys: tensile_strength is the Brazilian, ucs_to_tensile_ratio UCS over it.
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
slurm: {time: "00:30:00"}
