# jiang_bond on a grain-based specimen: the law under test on the boundaries of Voronoi grains (the test
# scenarios' voronoi_grains modifier, mean size `grain_size`, 5 mm), and stronger bonds of the same law inside
# the grains, standing for the mineral crystals. Both sets are physically admissible (contact_laws/README.md §4).
description: admissible jiang_bond, grain boundaries and grain interiors
contact_law:
  name: jiang_bond
  modulus: 100 GPa
  stiffness_ratio: 2.5
  width_factor: 1.0
  tensile_strength: 30 MPa        # σ_t of a grain-boundary bond
  compressive_strength: 2000 MPa
  shear_strength: 300 MPa
  envelope: log
  rolling_strength: plastic
  rolling_factor: 1.0
  friction: 1.0
  rolling_residual: 3.0
  strength_scatter: normal
  scatter_cv: 0.2
group_contact_law:
  # Both discs in one grain, by voronoi_grains' grain ids.
  - within: grain
    tensile_strength: 90 MPa      # σ_t of a bond inside a grain
