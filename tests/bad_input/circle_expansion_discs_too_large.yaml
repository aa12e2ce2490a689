# expect: specimen.r_max: discs this large leave no room in the circle (r_max must be below a quarter of the diameter)
seed: 1
contact_law: {name: linear, modulus: 10 GPa}
specimen: {packer: circle_expansion, diameter: 10 mm, r_min: 1 mm, r_max: 2.5 mm, stress: 0.1 MPa}
phases:
  - {name: settle, stop: {steps: 1}}
