# A small sweep for the tests: the tradeoff tests' 600-disc bonded uniaxial test at two tensile strengths and
# two seeds.
sweep: small
scenario: ../tradeoff/small_uniaxial.yaml
axes:
  - {key: contact_law.tensile_strength, values: [8 MPa, 40 MPa]}
seeds: ["1", "2"]
figures: [ucs, young_modulus, macro_cracks]
plot: {x: contact_law.tensile_strength, y: [ucs]}
