# expect: lo (40 MPa) must be below hi (10 MPa)
calibrate: bad
suite: ../calibrate/tiny_suite.yaml
free:
  - {key: contact_law.tensile_strength, lo: 40 MPa, hi: 10 MPa}
