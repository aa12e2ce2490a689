# granular_10k with a Lua script called every 100 steps (scenarios/bench/observe.lua), to measure what
# scripting costs: compare `rockdem bench` on this file with granular_10k.yaml.
name: granular_10k_lua
seed: 1
thickness: 1
material: {density: 1, mass_model: sphere}
contact_law: {name: linear, kn: 1.0e5, ks: 28571.428571428572, friction: 0.5, gamma_n: 50, gamma_s: 25}
integration: {timestep: 5.0e-4, local_damping: 0}
neighbor: {skin: 0.4}
specimen:
  packer: from_file
  file: granular_10k/packing.txt
  columns: [id, x, y, r, class]
  walls: box
  x_min: 0
  x_max: 260.072227
  y_min: 0
  y_max: 260.072227
recorders: [{kind: series, every: 1000}]
phases:
  - name: load
    controllers: [{kind: platen, walls: top, velocity: 0.05}]
    lua: {script: observe.lua, every: 100, columns: ["axial[Pa]"]}
    stop: {steps: 10000}
