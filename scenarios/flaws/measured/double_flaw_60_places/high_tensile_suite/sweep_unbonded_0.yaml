# The same suite as sweep.yaml with the strip's tensile strength at 1,000 and 2,000 MPa and no unbonded pairs
# (unbonded_fraction 0 instead of 0.3), seeds 1–5, 827-disc specimens. Experiments, not calibrated sets.
#   rockdem sweep scenarios/flaws/measured/double_flaw_60_places/high_tensile_suite/sweep_unbonded_0.yaml --jobs 2
sweep: jiang_high_tensile_unbonded_0_suite
description: jiang_bond with the strip's tensile strength at 1,000 and 2,000 MPa and no unbonded pairs, the suite over seeds 1–5, 827 discs
scenario: ../../../../ldb/suite.yaml
axes:
  - {key: contact_law.tensile_strength, values: ["1000 MPa", "2000 MPa"]}
  - {key: contact_law.unbonded_fraction, values: ["0"]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
