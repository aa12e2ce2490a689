# Scene A of the shared benchmark with masses by area (mass_model disc): the free-disc reference for
# granular_10k_clumps.yaml, 12,001 steps like it (the first 2,001 with the platen still).
name: granular_10k_disc_mass
seed: 1
thickness: 1
material:
  density: 1
  mass_model: disc
contact_law:
  name: linear
  kn: 1.0e5
  ks: 28571.428571428572  # 2/7·kn, LAMMPS's default kt
  friction: 0.5
  gamma_n: 50             # LAMMPS γn: c_n = γn·m_eff
  gamma_s: 25             # LAMMPS γt = γn/2
integration:
  timestep: 5.0e-4
  local_damping: 0
neighbor:
  skin: 0.4               # LAMMPS `neighbor 0.4 bin`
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
  - kind: series
    every: 1000
phases:
  - name: rest
    stop: {steps: 2001}
  - name: load
    controllers: [{kind: platen, walls: top, velocity: 0.05}]
    stop: {steps: 10000}
