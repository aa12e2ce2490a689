# The calibration tests' law: jiang_bond with strength scatter.
description: jiang_bond for the calibration tests
contact_law: {name: jiang_bond, modulus: 60 GPa, stiffness_ratio: 2.5, tensile_strength: 20 MPa, compressive_strength: 400 MPa,
              shear_strength: 60 MPa, rolling_factor: 0.1, strength_scatter: normal, scatter_cv: 0.2}
