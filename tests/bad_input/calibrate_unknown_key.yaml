# expect: free[0].hgh: unknown key
calibrate: bad
suite: ../calibrate/tiny_suite.yaml
free:
  - {key: contact_law.tensile_strength, lo: 10 MPa, hgh: 40 MPa}
