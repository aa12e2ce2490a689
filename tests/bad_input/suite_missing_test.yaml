# expect: tests[0].scenario: no such scenario
suite: broken
law: jiang_bond
tests:
  - {name: uniaxial, scenario: no_such_test.yaml}
