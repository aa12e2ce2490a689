# expect: clumps: a clump's mass is its area's (the `disc` mass model); the scenario uses `sphere`
name: bad
seed: 1
material: {density: 2650 kg/m^3, mass_model: sphere}
contact_law: {name: linear, kn: 1.0e6, friction: 0.5}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases:
  - name: clump
    modifiers: [{kind: clumps}]
    stop: {steps: 10}
