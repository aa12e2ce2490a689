# Made by: rockdem calibrate scenarios/ldb/calibrate_jiang_clumps.yaml
# from the law file scenarios/ldb/laws/jiang_bond_clumps.yaml: the best feasible point (eval 7, objective 33.095, seeds 1 2 3 4 5). Values in SI.
description: jiang_bond_clumps calibrated by `rockdem calibrate scenarios/ldb/calibrate_jiang_clumps.yaml` (eval 7, objective 33.1)
contact_law:
  name: jiang_bond
  modulus: 78643875011.761948
  stiffness_ratio: 2.5
  width_factor: 1.0
  tensile_strength: 129979569.59428814
  compressive_strength: 2000 MPa
  shear_strength: 300 MPa
  envelope: log
  rolling_strength: plastic
  rolling_factor: 1.0
  friction: 1.0
  rolling_residual: 3.0
  unbonded_fraction: 0.32044723383363588
  strength_scatter: normal
  scatter_cv: 0.2
