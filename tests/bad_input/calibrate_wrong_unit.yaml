# expect: free[0].lo: 
calibrate: bad
suite: ../calibrate/tiny_suite.yaml
free:
  - {key: contact_law.tensile_strength, lo: 10 mm, hi: 40 mm}
