# What the settings of the Lac du Bonnet uniaxial test cost in accuracy (827 discs):
#   rockdem tradeoff scenarios/ldb/tradeoff_uniaxial.yaml --jobs 2
# The reference is tight (a small time-step safety factor, a slow platen, a strict end of the bonding phase);
# each variant changes one setting from it. The table gives the CPU time and steps against the error of
# every figure, and the settings recommended for the tolerance, checked together.
tradeoff: ldb_uniaxial_tradeoff
description: Lac du Bonnet uniaxial compression with jiang_bond, 827 discs; errors relative to a tight reference.
scenario: uniaxial.yaml
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
reference: ["integration.safety=0.5", "phases.1.controllers.0.velocity=0.02 m/s", "phases.0.stop.equilibrium=1.0e-4"]
tolerance: 0.02
variants:
  - {setting: time-step safety factor, key: integration.safety, values: [0.8, 0.95]}
  - {setting: loading rate (platen speed), key: phases.1.controllers.0.velocity, values: [0.05 m/s, 0.1 m/s, 0.2 m/s, 0.4 m/s]}
  - {setting: local damping, key: integration.local_damping, values: [0.5, 0.8]}
  - {setting: neighbour skin, key: neighbor.skin, values: [0.05 mm, 0.4 mm]}
  - {setting: end of the bonding phase (unbalanced ratio), key: phases.0.stop.equilibrium, values: [1.0e-3, 1.0e-2]}
