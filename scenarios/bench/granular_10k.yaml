# Scene A of the shared benchmark: 10,000 discs, linear spring–dashpot contacts with Coulomb friction,
# fixed side and bottom walls, the top platen moving down at 0.05 for 10,000 steps. The same scene as
# granular_10k/lammps_sceneA.in (LAMMPS gran/hooke/history), in the LAMMPS units of the packing file.
name: granular_10k
seed: 1
thickness: 1
material:
  density: 1            # with mass_model sphere: m = 4/3·π·r³, as LAMMPS atom_style sphere
  mass_model: sphere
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
  - name: load
    controllers:
      - kind: platen
        walls: top
        velocity: 0.05
    stop:
      steps: 10000
