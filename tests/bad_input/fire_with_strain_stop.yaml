# expect: phases[0].minimiser: FIRE reaches a static state, its path is not physical
name: bad
seed: 1
contact_law: {name: linear, kn: 1.0e6, friction: 0.5}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases:
  - name: load
    minimiser: fire
    controllers: [{kind: platen, walls: top, velocity: 0.01}]
    stop: {axial_strain: 0.01, equilibrium: 1.0e-4}
