# Two points, one of which fails (its loading phase may run only 50 steps, "more than max_steps"): for the
# tests of failed points, on both engines.
sweep: one_fails
scenario: ../tradeoff/small_uniaxial.yaml
axes:
  - key: phases.1.stop
    values: ["{peak_drop: 0.3, axial_strain: 0.02}", "{peak_drop: 0.3, axial_strain: 0.02, max_steps: 50}"]
seeds: ["1"]
figures: [ucs]
