# Lac du Bonnet granite: the laboratory figures the LdB scenarios are calibrated against (the suite prints
# its results beside them). Copied from the project's reference notes; `source` names where each figure comes
# from and `confidence` how well it is pinned down:
#   confirmed  - read in a public source
#   literature - the commonly quoted value (Potyondy & Cundall 2004, Table 1; Martin & Chandler 1994)
#   derived    - computed from the figures above it
# `tolerance` is the calibration band the project aims for (absolute for ν and φ, relative otherwise).
rock: Lac du Bonnet granite
targets:
  young_modulus:      {value: 69.0e9, unit: Pa, tolerance: 0.10, relative: true, source: "Potyondy & Cundall 2004", confidence: literature}
  poisson_ratio:      {value: 0.26, unit: "-", tolerance: 0.05, relative: false, source: "Potyondy & Cundall 2004", confidence: literature}
  ucs:                {value: 200.0e6, unit: Pa, tolerance: 0.10, relative: true, source: "Martin & Chandler 1994", confidence: confirmed}
  brazilian_strength: {value: 9.3e6, unit: Pa, tolerance: 0.15, relative: true, source: "Potyondy & Cundall 2004", confidence: literature}
  direct_tensile_strength: {value: 6.9e6, unit: Pa, tolerance: 0.20, relative: true, source: "Rock Mech Rock Eng (2019), doi 10.1007/s00603-019-01946-x", confidence: confirmed}
  friction_angle:     {value: 59.0, unit: deg, tolerance: 5.0, relative: false, source: "Potyondy & Cundall 2004 (Hoek-Brown fit)", confidence: literature}
  cohesion:           {value: 30.0e6, unit: Pa, source: "Potyondy & Cundall 2004", confidence: literature}
  crack_initiation_ratio: {value: 0.45, range: [0.35, 0.55], unit: "sigma_ci / UCS", source: "Nicksiar & Martin 2013, Eng Geol 154 (0.42-0.47)", confidence: confirmed}
  ucs_to_tensile_ratio: {value: 21.5, minimum: 15, unit: "-", source: "200 / 9.3 (UCS / Brazilian)", confidence: derived}
  ucs_to_direct_tensile_ratio: {value: 29.0, unit: "-", source: "200 / 6.9 (UCS / direct tension)", confidence: derived}
