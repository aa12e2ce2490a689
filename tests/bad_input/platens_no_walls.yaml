# expect: phases[0].modifiers[0].walls: name at least one wall
seed: 1
contact_law: {name: linear, modulus: 10 GPa}
specimen: {packer: hex_lattice, columns: 6, rows: 6, radius: 1 mm}
phases:
  - name: platens
    modifiers: [{kind: platens, walls: []}]
    stop: {steps: 1}
