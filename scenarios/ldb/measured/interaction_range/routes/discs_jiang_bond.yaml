# The interaction range on one route of the route table (scenarios/ldb/README.md, "Every route by one rule"):
# suite.yaml with jiang_bond at its calibrated best point (the shipped set (calibrate_jiang_admissible, eval 4), values rounded to 4 figures),
# the bond installers' interaction_range γ = 1 (off), 1.1 and 1.2, seeds 1–5. run_routes.sh runs all six.
sweep: range_discs_jiang_bond
description: interaction range 1, 1.1, 1.2 on discs jiang bond at its calibrated best point
scenario: ../../../suite.yaml
set: [law=jiang_bond]
axes:
  - {key: vars.interaction_range, values: ["1", "1.1", "1.2"]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
