# expect: a scenario must be a map of keys
- name: bad
- seed: 1
