# Loading to 80 % of an earlier run's peak axial stress, then holding it for 20,000 steps
# (lua/paths/hold_fraction_of_peak.lua). The peak given here, 2.33 MPa, is an example value: pass your earlier
# run's with --set phases.1.lua.args.peak=<Pa>.
name: hold_fraction_of_peak
seed: 42
material: {density: 2650 kg/m^3}
contact_law: {name: linear, modulus: 500 MPa, stiffness_ratio: 2.5, friction: 0.5}
packing_contact_law: {friction: 0.1}
specimen: {packer: radius_expansion, width: 20 mm, height: 40 mm, r_min: 0.5 mm, r_max: 0.83 mm, stress: 0.1 MPa}
recorders: [{kind: series, every: 50}]
phases:
  - name: consolidate
    controllers: [{kind: servo_wall, walls: [left, right, bottom, top], stress: 1 MPa}]
    stop: {equilibrium: 1.0e-3, servo_tolerance: 0.005, max_steps: 200000}
  - name: load_and_hold
    controllers:
      - {kind: servo_wall, walls: [left, right], stress: 1 MPa, gain: 0.9}
      - {kind: platen, walls: [top, bottom], velocity: 0.02 m/s}
    lua:
      script: ../../lua/paths/hold_fraction_of_peak.lua
      every: 10
      columns: ["holding[-]", "target[Pa]"]
      args: {peak: 2.33 MPa, fraction: 0.8, velocity: 0.02 m/s, hold_steps: 20000}
    stop: {max_steps: 2000000}
