# expect: phases[0].modifiers[0].chord_ratio: the chord is longer than the jaw's diameter: at most radius_ratio (1.2)
seed: 1
contact_law: {name: linear, modulus: 10 GPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: jaws
    modifiers: [{kind: jaws, radius_ratio: 1.2, chord_ratio: 1.3}]
    stop: {steps: 1}
