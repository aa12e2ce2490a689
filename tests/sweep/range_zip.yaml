# Ranges and zip: three friction values with three stiffness ratios, pairwise (check only).
sweep: range_zip
scenario: ../tradeoff/small_uniaxial.yaml
axes:
  - {key: contact_law.friction, from: "0.2", to: "0.6", step: "0.2"}
  - {key: contact_law.stiffness_ratio, values: ["1.5", "2.0", "2.5"]}
combine: zip
