# Cyclic loading with increasing amplitude on a small biaxial specimen (about 480 discs), driven by
# lua/paths/cyclic.lua: loading to 1.6, 1.9, 2.2 MPa of axial stress, unloading to 1.2 MPa each time, at
# 1 MPa confining stress.
name: cyclic_biaxial
seed: 42
material: {density: 2650 kg/m^3}
contact_law: {name: linear, modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}
packing_contact_law: {friction: 0.1}
specimen: {packer: radius_expansion, width: 20 mm, height: 40 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 0.1 MPa}
recorders: [{kind: series, every: 20}]
phases:
  - name: consolidate
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.005, max_steps: 200000}
  - name: cycles
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: 1 MPa, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.02 m/s}
    lua:
      script: ../../lua/paths/cyclic.lua
      every: 10
      columns: ["loading[-]", "target[Pa]"]
      args: {first_peak: 1.6 MPa, peak_step: 0.3 MPa, unload_to: 1.2 MPa, velocity: 0.02 m/s, cycles: 3}
    stop: {max_steps: 2000000}
