# Targets for the calibration tests (the suite's targets format).
rock: a made-up rock
targets:
  ucs: {value: 80.0e6, unit: Pa, tolerance: 0.10, relative: true, source: "made up"}
  young_modulus: {value: 40.0e9, unit: Pa, tolerance: 0.5, relative: true, source: "made up"}
  cohesion: {value: 10.0e6, unit: Pa, source: "no band: not in the objective"}
