# expect: phases[0].modifiers[0].aspect_ratio: clumps: with 2 members the aspect ratio must be below 2 (at 2 they no longer overlap)
name: bad
seed: 1
contact_law: {name: linear, kn: 1.0e6, friction: 0.5}
specimen: {packer: hex_lattice, columns: 4, rows: 4, radius: 1 mm}
phases:
  - name: clump
    modifiers: [{kind: clumps, members: 2, aspect_ratio: 2.5}]
    stop: {steps: 10}
