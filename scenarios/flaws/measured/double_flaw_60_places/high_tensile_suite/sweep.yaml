# What the double flaw's coalescing jiang_bond sets are as a rock: the Lac du Bonnet suite (scenarios/ldb/suite.yaml,
# every lab test) with the shipped jiang_bond set's strip tensile strength raised to 600, 800,
# 1,000 and 2,000 MPa, seeds 1–5, 827-disc specimens. Experiments, not calibrated sets.
#   rockdem sweep scenarios/flaws/measured/double_flaw_60_places/high_tensile_suite/sweep.yaml --jobs 2   (4.5 min here; sweep_unbonded_0.yaml the same without unbonded pairs)
sweep: jiang_high_tensile_suite
description: jiang_bond with the strip's tensile strength at 600-2,000 MPa, the suite over seeds 1–5, 827 discs
scenario: ../../../../ldb/suite.yaml
axes:
  - {key: contact_law.tensile_strength, values: ["600 MPa", "800 MPa", "1000 MPa", "2000 MPa"]}
seeds: ["1", "2", "3", "4", "5"]
figures: [young_modulus, poisson_ratio, ucs, sigma_ci, sigma_cd, tensile_strength, direct_tensile_strength, friction_angle,
          cohesion, ucs_to_tensile_ratio]
