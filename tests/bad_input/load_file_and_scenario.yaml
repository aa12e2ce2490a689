# expect: specimen: give exactly one of file (a state file) or scenario (a specimen builder)
seed: 1
contact_law: {name: linear, modulus: 10 GPa}
specimen: {packer: load}
phases:
  - {name: load, stop: {steps: 10}}
