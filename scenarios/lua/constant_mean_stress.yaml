# A biaxial test at constant mean stress p = 1 MPa (lua/paths/constant_mean_stress.lua): the platens close
# while the side walls' target follows 2p − σ_axial, to 5 % axial strain.
name: constant_mean_stress
seed: 42
material: {density: 2650 kg/m^3}
contact_law: {name: linear, modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}
packing_contact_law: {friction: 0.1}
specimen: {packer: radius_expansion, width: 20 mm, height: 40 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 0.1 MPa}
recorders: [{kind: series, every: 100}]
phases:
  - name: consolidate
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.005, max_steps: 200000}
  - name: shear
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: 1 MPa, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.02 m/s}
    lua:
      script: ../../lua/paths/constant_mean_stress.lua
      every: 10
      columns: ["mean_stress[Pa]"]
      args: {mean_stress: 1 MPa, axial_strain: 0.05}
    stop: {max_steps: 2000000}
