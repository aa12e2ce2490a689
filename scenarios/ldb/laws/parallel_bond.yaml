description: parallel_bond (Potyondy & Cundall 2004) calibrated to the E and UCS of Lac du Bonnet granite
contact_law:
  name: parallel_bond
  modulus: 62 GPa
  stiffness_ratio: 2.5
  friction: 0.5
  bond_modulus: 62 GPa
  bond_stiffness_ratio: 2.5
  radius_multiplier: 1.0
  tensile_strength: 157 MPa
  shear_strength: 157 MPa
  strength_scatter: normal
  scatter_cv: 0.23
