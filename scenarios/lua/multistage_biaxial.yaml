# Multi-stage biaxial test on one specimen (lua/paths/multistage_confining.lua): sheared at 0.5 MPa of
# confinement until the deviator has dropped 3 % past its peak (or 3 % more strain), then at 1 MPa, then 2 MPa.
name: multistage_biaxial
seed: 42
material: {density: 2650 kg/m^3}
contact_law: {name: linear, modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}
packing_contact_law: {friction: 0.1}
specimen: {packer: radius_expansion, width: 20 mm, height: 40 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 0.1 MPa}
recorders: [{kind: series, every: 100}]
phases:
  - name: consolidate
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 0.5 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.005, max_steps: 200000}
  - name: stages
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: 0.5 MPa, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.02 m/s}
    lua:
      script: ../../lua/paths/multistage_confining.lua
      every: 20
      columns: ["stage[-]", "confining_target[Pa]"]
      args: {confining: [0.5 MPa, 1 MPa, 2 MPa], drop: 0.03, stage_strain: 0.03}
    stop: {max_steps: 3000000}
