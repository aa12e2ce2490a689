# expect: algorithm: 'newton' is not allowed
calibrate: bad
suite: ../calibrate/tiny_suite.yaml
algorithm: newton
free:
  - {key: contact_law.tensile_strength, lo: 10 MPa, hi: 40 MPa}
