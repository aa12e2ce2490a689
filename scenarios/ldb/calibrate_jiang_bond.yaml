# A calibration of jiang_bond's two strengths to the Lac du Bonnet figures, over five seeds, with the
# constraints a sound bonded specimen should meet (keys a report does not have yet are said to be not
# measured, and count as met):
#   rockdem calibrate scenarios/ldb/calibrate_jiang_bond.yaml --jobs 2
# Each point runs the whole suite (six tests) once per seed: five suite runs, each about 44 s of one core on
# the loaded 2-core machine (the README's measurement), so a point takes a few minutes at --jobs 2.
calibrate: ldb_calibrate_jiang_bond
description: jiang_bond's tensile and shear strengths against UCS, E and both tensile strengths of Lac du Bonnet granite.
suite: suite.yaml
seeds: 5
free:
  - {key: contact_law.tensile_strength, lo: 30 MPa, hi: 80 MPa, log: true, start: 50 MPa}
  - {key: contact_law.shear_strength, lo: 400 MPa, hi: 1000 MPa, log: true, start: 700 MPa}
figures:
  - {figure: ucs, weight: 1}
  - {figure: young_modulus, weight: 1}
  - {figure: brazilian_strength, weight: 1}
  - {figure: direct_tensile_strength, weight: 0.5}
constraints:
  - {figure: sigma_cd/ucs, min: 0.7}
  - {figure: tangent_modulus_at_half_peak/initial_tangent_modulus, min: 0.85}
  - {figure: broken_bond_fraction_at_half_peak, max: 0.02}
  - {figure: admissible, equals: true}
algorithm: cobyla
max_evals: 30
tolerance: 1.0e-3
