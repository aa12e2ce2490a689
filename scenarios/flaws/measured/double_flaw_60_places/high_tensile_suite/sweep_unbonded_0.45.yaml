# The same suite as sweep.yaml with the strip's tensile strength at 1,000 and 2,000 MPa and 45 % of the pairs unbonded
# (unbonded_fraction 0.45 instead of 0.3), seeds 1–5, 827-disc specimens. Experiments, not calibrated sets.
#   rockdem sweep scenarios/flaws/measured/double_flaw_60_places/high_tensile_suite/sweep_unbonded_0.45.yaml --jobs 2
sweep: jiang_high_tensile_unbonded_0.45_suite
description: jiang_bond with the strip's tensile strength at 1,000 and 2,000 MPa and 45 % of the pairs unbonded, the suite over seeds 1–5, 827 discs
scenario: ../../../../ldb/suite.yaml
axes:
  - {key: contact_law.tensile_strength, values: ["1000 MPa", "2000 MPa"]}
  - {key: contact_law.unbonded_fraction, values: ["0.45"]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
