# The Lac du Bonnet suite (six lab tests, φ fitted) with both laws on five packings of the specimens
# (`vars.packing_seed` 1–5: specimen.yaml and specimen_disc_circle.yaml, each built once per packing and cached),
# each bonded with the draws of seeds 1–5: how much of a figure's spread is the packing's and how much the bonds'.
# suite_sweep.yaml varies only the bonds, on packing 7.
#   rockdem sweep scenarios/ldb/suite_packings_sweep.yaml --jobs 2
sweep: ldb_suite_packings
description: The Lac du Bonnet suite, jiang_bond and parallel_bond, packings 1–5 × bond seeds 1–5, 827-disc specimens.
scenario: suite.yaml
axes:
  - {key: law, values: [jiang_bond, parallel_bond]}
  - {key: vars.packing_seed, values: [1, 2, 3, 4, 5]}
seeds: ["1", "2", "3", "4", "5"]
# The suite's report.json keys: tensile_strength is the Brazilian, ucs_to_tensile_ratio UCS over it.
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
slurm: {time: "00:30:00"}
