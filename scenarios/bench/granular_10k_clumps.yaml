# Scene A of the shared benchmark built of rigid clumps: every disc of the granular_10k packing replaced by a
# clump of two overlapping discs of its area (aspect ratio 1.5, 20,000 member discs), grown in place for 2,000
# steps, then the top platen moves down at 0.05 for 10,000 steps. Masses by area (mass_model disc, as clumps
# need). Its cost per member-disc step is compared with granular_10k_disc_mass.yaml, the same scene of free
# discs with the same mass model (scenarios/bench/README.md, Speed: `rockdem bench` on both).
name: granular_10k_clumps
seed: 1
thickness: 1
material: {density: 1, mass_model: disc}
contact_law:
  name: linear
  kn: 1.0e5
  ks: 28571.428571428572
  friction: 0.5
  gamma_n: 50
  gamma_s: 25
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
recorders:
  - {kind: series, every: 1000}
phases:
  - name: clump
    modifiers: [{kind: clumps, members: 2, aspect_ratio: 1.5, growth_steps: 2000, growth_damping: 0}]
    stop: {steps: 1}
  - name: load
    controllers: [{kind: platen, walls: top, velocity: 0.05}]
    stop: {steps: 10000}
