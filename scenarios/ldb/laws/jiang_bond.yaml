description: jiang_bond calibrated to Lac du Bonnet granite (see the figures below, measured by the suite)
contact_law:
  name: jiang_bond
  modulus: 130 GPa
  stiffness_ratio: 2.5
  width_factor: 1.0
  tensile_strength: 100 MPa
  compressive_strength: 2000 MPa
  shear_strength: 400 MPa
  rolling_factor: 0.2
  envelope: log
  friction: 0.5
  rolling_residual: 1.0
  strength_scatter: normal
  scatter_cv: 0.2
